#pragma once
// The editor's commands: one table that the key handler, the menu bar and the help window all read,
// so a key binding is written once.
#include <string>
#include <vector>

#include "input_event.hpp"
#include "panels.hpp"
#include "settings.hpp"

namespace lightlab {

/// Which of the editor's optional windows are shown.
struct EditorWindows {
  bool help = false;
  bool probe = false;
  bool accuracy = false;
  bool errorMap = false;  ///< the error map view over the viewport
  bool screenshotOptions = false;
};

/// What only the application can do (files, history, camera, dialogs); the commands ask it.
class CommandHost {
 public:
  virtual ~CommandHost() = default;
  virtual void undo() = 0;
  virtual void redo() = 0;
  virtual bool canUndo() const = 0;
  virtual bool canRedo() const = 0;
  virtual void openModelDialog() = 0;
  virtual void openModel(const std::string& source) = 0;  ///< a recent file or builtin:NAME
  virtual std::vector<std::string> recentFiles() const = 0;
  virtual void saveSetup() = 0;  ///< to the current setup file, or ask for one
  virtual void saveSetupAs() = 0;
  virtual void loadSetupDialog() = 0;
  virtual void exportDialog() = 0;
  virtual void screenshot() = 0;
  virtual void frameModel() = 0;
  virtual void resetCamera() = 0;
  /// Looks at the model from yaw / pitch (OrbitCamera's angles), framed: the numpad views.
  virtual void viewFrom(float yawDeg, float pitchDeg) = 0;
  /// The UI one step larger (+1), smaller (-1), or back to the monitor's scale (0).
  virtual void stepUiScale(int step) = 0;
  virtual void closeDialogs() = 0;
  virtual void quit() = 0;
};

/// What a command acts on.
struct CommandContext {
  Settings& settings;
  LightPanelState& light;
  EditorWindows& windows;
  CommandHost& host;
};

/// A key with the modifiers it needs (kModCtrl, kModShift).
struct KeyChord {
  int key = 0;
  int mods = 0;
};

/// One thing the user can do, with its keys (up to two, key 0 = none) and the menu that lists it.
struct Command {
  const char* id;     ///< stable name, for tests and logs
  const char* label;  ///< what the menu and the help window say
  KeyChord keys[2];
  const char* menu;      ///< "File", "Edit", "View", "Help", or nullptr for keys only
  bool separatorBefore;  ///< in its menu
  bool repeats;          ///< also acts on key repeat (steps), not only on the press
  void (*action)(CommandContext&, int mods);
  bool (*checked)(const CommandContext&);  ///< a toggle's state for the menu, or nullptr
  bool (*enabled)(const CommandContext&);  ///< nullptr = always
};

/// Every command, in menu order.
const std::vector<Command>& commands();

/// The command a key press runs: exact modifiers first; Shift is otherwise ignored (it refines
/// some commands, e.g. 1-degree arrow steps), Ctrl never is. nullptr when the key does nothing.
const Command* commandForKey(int key, int mods, bool repeat);

/// Runs the command a key event asks for; returns it, or nullptr (releases, unbound keys).
const Command* dispatchKey(CommandContext& context, const InputEvent& event);

/// "Ctrl+Shift+Z", "F12", "Left".
std::string chordText(const KeyChord& chord);
/// All of a command's keys: "H or F1"; empty when it has none.
std::string keysText(const Command& command);

/// One row of the help window: keys or gesture, and what it does.
struct HelpRow {
  std::string keys;
  std::string does;
};
/// The mouse gestures, then every command that has a key.
std::vector<HelpRow> helpRows();

/// The menus of the menu bar, in order, and the commands each lists.
const std::vector<const char*>& menuNames();
std::vector<const Command*> menuCommands(const std::string& menu);

/// Draws the main menu bar from the table, `rightLabel` at its right end. Returns its height.
float commandMenuBar(CommandContext& context, const std::string& rightLabel);

/// The keys and mouse gestures, as a window.
void helpWindow(bool* open);

}  // namespace lightlab
