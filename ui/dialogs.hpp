#pragma once
// The editor's small dialogs (ImGui windows): a path prompt with recent files, screenshot options, and
// the offer to restore a crashed session's work.
#include <string>
#include <vector>

#include "file_browser.hpp"

namespace lightlab {

/// A window asking for one file path through a file browser. open() shows it; draw() returns true the
/// frame the user confirms.
class PathDialog {
 public:
  /// `confirm` labels the button ("Open", "Save"); `options` say which files are listed.
  void open(std::string title, std::string confirm, std::string path, BrowseOptions options = {});
  bool isOpen() const { return m_open; }
  void close() { m_open = false; }
  /// Draws the window if open; `recent` (may be null) is listed for picking. On confirm, `path` is set.
  bool draw(const std::vector<std::string>* recent, std::string& path);

 private:
  bool m_open = false;
  bool m_focus = false;
  std::string m_title, m_confirm;
  FileBrowser m_browser;
};

/// The filters of the editor's dialogs.
BrowseOptions modelBrowse();             ///< .gltf / .glb and the built-ins
BrowseOptions setupBrowse(bool saving);  ///< .json / .png (a LightLab PNG carries its setup); saving: .json
BrowseOptions exportBrowse();            ///< .gltf / .glb, saving

/// How the next screenshot is taken; F12 repeats the last ones.
struct ScreenshotOptions {
  bool viewportSize = true;  ///< else width x height
  int width = 1920;
  int height = 1080;
  int arrows = 0;  ///< 0 as in the viewport, 1 without, 2 with
  bool transparent = false;
  bool autoName = true;  ///< <model>_NNN.png in `folder`, else `path`
  std::string folder = ".";
  std::string path = "screenshot.png";
  bool annotated = false;  ///< draw the pinned probes' marks and a legend into the PNG
};

/// The screenshot options window; returns true when "Take" is pressed.
bool screenshotDialog(bool* open, ScreenshotOptions& options, int maxSize, int viewportWidth,
                      int viewportHeight);

/// How long the message line shows a message before it dismisses itself, in seconds: a note 4 s plus
/// time to read a long one (at most 12 s); an error 20 s (or until clicked away).
double messageLifetime(bool error, std::size_t length);

/// What the user answered the restore offer.
enum class RestoreChoice { Pending, Restore, Discard };

/// A modal offering back the setup a session that ended abnormally autosaved: `what` describes the
/// setup, `when` says when it was saved. Returns the choice the frame a button is pressed.
RestoreChoice restoreDialog(const std::string& what, const std::string& when);

}  // namespace lightlab
