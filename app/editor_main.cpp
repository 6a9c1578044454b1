// lightlab: the interactive editor (GLFW + Dear ImGui) for the seed's ambient + diffuse light.
#include <malloc.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>

#include "background_load.hpp"
#include "editor_app.hpp"
#include "editor_files.hpp"
#include "editor_window.hpp"

namespace {

// The loop of Dear ImGui's example_glfw_opengl3: wait for input, new frame, UI and scene, draw, swap.
int runEditor(const lightlab::EditorOptions& options) {
  lightlab::EditorWindow window;
  if (!window.open(options.width, options.height, (lightlab::editorConfigDir() / "imgui.ini").string()))
    return 1;
  lightlab::Editor editor(options, window);
  while (!window.shouldClose() && !editor.quitRequested()) {
    if (!window.waitForFrame()) continue;  // idle: nothing changed
    window.newFrame();
    try {
      editor.frame();  // input, panels, viewport
      window.present();
      editor.afterPresent();
    } catch (const std::exception& e) {
      // The editor keeps running: whatever failed is reported and the next frame starts clean.
      editor.showError(e.what());
      window.abandonFrame();
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
#if defined(__GLIBC__)
  // One malloc arena, as lightlab-render has: the load worker's freed file buffers are then reusable by
  // the GL thread's vertex streams instead of faulting in fresh pages (see render_main.cpp).
  mallopt(M_ARENA_MAX, 1);
#endif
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
  const int rc = runEditor(options);
  if (lightlab::BackgroundLoad::detachedWorkers() > 0) {
    // A load that could not be cancelled is still running: end without static destructors under it
    // (the settings, layout and recent files are written by now).
    std::fflush(nullptr);
    std::_Exit(rc);
  }
  return rc;
}
