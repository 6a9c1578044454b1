// The sweep's GL half, apart from sweep.cpp so the pure parts link without a GL provider.

#include "png_io.hpp"
#include "sweep.hpp"
#include "timing.hpp"

namespace lightlab {

SweepResult renderSweep(Renderer& renderer, const Settings& settings, TiledRender& tiles,
                        const SweepSpec& spec, const std::string& output) {
  const auto start = Clock::now();
  const std::vector<float> angles = sweepAngles(spec);
  const int w = settings.output.width, h = settings.output.height;
  ContactSheet sheet(int(angles.size()), w, h);
  SweepResult result;
  for (std::size_t i = 0; i < angles.size(); ++i) {
    Settings s = settings;
    s.light.direction = sweepDirection(settings.light.direction, angles[i]);
    const std::string path = sweepFrameName(output, int(i), int(angles.size()));
    PngStreamWriter png(path, w, h, settingsToJson(s), settings.output.pngCompression);
    sheet.beginFrame(int(i), angles[i]);
    result.last = tiles.run(renderer, s, [&](const std::uint8_t* rgba, int rows) {
      png.writeRows(rgba, rows);
      sheet.addRows(rgba, rows);
    });
    png.finish();
    result.files.push_back(path);
  }
  const std::string sheetPath = sweepSheetName(output);
  // No settings chunk: the sheet is not one picture that --settings could reproduce.
  writePng(sheetPath, sheet.layout().width, sheet.layout().height, sheet.pixels(), "",
           settings.output.pngCompression);
  result.files.push_back(sheetPath);
  result.totalMs = msSince(start);
  return result;
}

}  // namespace lightlab
