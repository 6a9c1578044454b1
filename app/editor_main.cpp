// lightlab: the interactive editor (GLFW + Dear ImGui) for the seed's ambient + diffuse light.
#include <CLI/CLI.hpp>
#include <iostream>

#include "editor_app.hpp"
#include "editor_files.hpp"

int main(int argc, char** argv) {
  lightlab::EditorOptions options;
  CLI::App app{"LightLab editor: tune the seed's directional light (ambient + diffuse) on a model."};
  app.set_version_flag("--version", std::string("lightlab ") + LIGHTLAB_VERSION);
  app.add_option("MODEL", options.model,
                 "A .gltf/.glb file or builtin:NAME (pyramid, cube, sphere, torus, plane)")
      ->capture_default_str();
  app.add_option("--settings", options.settingsFile,
                 "Light setup to start with (.json, or a PNG written by LightLab); Ctrl+S saves back to it")
      ->check(CLI::ExistingFile);
  std::string size = std::to_string(options.width) + "x" + std::to_string(options.height);
  app.add_option("--size", size, "Window size WxH")->capture_default_str();
  app.add_option("--screenshot-dir", options.screenshotDir, "Folder for F12 screenshots (<model>_NNN.png)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (!lightlab::parseSize(size, 16384, options.width, options.height)) {
    std::cerr << "lightlab: error: --size: expected WxH, e.g. 1280x800 (got '" << size << "')\n";
    return 2;
  }
  return lightlab::runEditor(options);
}
