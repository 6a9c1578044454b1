#pragma once
// The editor application: a GLFW window with the ImGui panels over the lit viewport.
#include <string>

namespace lightlab {

/// What the command line asks of the editor.
struct EditorOptions {
  std::string model = "builtin:pyramid";  ///< .gltf/.glb path or builtin:NAME
  std::string settingsFile;               ///< light setup to start with (also Ctrl+S's target)
  int width = 1280;                       ///< window size
  int height = 800;
  std::string screenshotDir = ".";  ///< where F12 writes <model>_NNN.png
};

/// Opens the window and runs until it is closed. Returns the process exit code (1 if no window).
int runEditor(const EditorOptions& options);

}  // namespace lightlab
