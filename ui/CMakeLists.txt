# ImGui panels and the viewport gizmo: edit Settings, issue no GL calls of their own.
add_library(lightlab_ui INTERFACE)
