# The GUI test: the real editor under Xvfb, driven with xdotool.
