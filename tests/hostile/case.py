"""One hostile case: what to run and what the contract expects of it."""
import collections

# lightlab-render's picture size when neither --size nor a settings file gives one
# (render/settings/settings.hpp, OutputSettings).
DEFAULT_SIZE = (1280, 720)

# What a lit picture must show. `background` is the clear colour (RGB; pass a non-black one, so a black
# speckle on the model cannot hide as background), `min_covered` the fraction of the picture the model
# must cover, `floor` the ambient floor no covered pixel may be darker than; `ceiling`, where a white
# fallback texture is the failure, the level no covered pixel's channels may all reach; `colour`, the
# RGB that at least 90% of the covered pixels must show within `tolerance` per channel.
Lit = collections.namedtuple("Lit", "background min_covered floor ceiling colour tolerance",
                             defaults=(None, None, 8))


def size_in(args):
    """(width, height) that --size in args asks for, or None."""
    if "--size" in args[:-1]:
        w, _, h = args[args.index("--size") + 1].partition("x")
        if w.isdigit() and h.isdigit():
            return int(w), int(h)
    return None


class Case:
    def __init__(self, name, args, expect, names=None, reason=None, output=None, keep_previous=True,
                 max_seconds=60, max_mb=2048, lit=None, editor_args=None, check=None,
                 max_line=600, preexec=None, warnings=(), size=None, big=None, editor_warnings=None):
        self.name = name
        self.args = args                # lightlab-render's arguments
        self.expect = expect            # exit code: 0 (a PNG), 1 (bad input), 2 (usage)
        self.names = names              # text the error line must contain (usually the file's name)
        self.reason = reason            # more text the error line must contain
        self.output = output            # the -o path, checked after the run
        self.keep_previous = keep_previous  # write a PNG there first: a failure must keep it, a success
                                            # must replace it
        self.max_seconds = max_seconds
        self.max_mb = max_mb
        self.lit = Lit(*lit) if lit is not None else None
        self.editor_args = editor_args  # also open these in the editor (None: not an editor case)
        self.check = check              # extra check(rc, stderr, work) -> problem text or None
        self.max_line = max_line
        self.preexec = preexec          # run in the child before exec (limits, signal dispositions)
        # Text of each stderr line the case expects besides the error line (warnings, notes): every other
        # line on stderr is a failure, and each of these must appear.
        self.warnings = tuple(warnings)
        # The same for the editor's stderr, where it differs (the editor also reports fallback normals).
        self.editor_warnings = self.warnings if editor_warnings is None else tuple(editor_warnings)
        # The picture's (width, height) on exit 0: given, else from --size, else the default.
        self.size = size or size_in(args) or DEFAULT_SIZE
        self.big = big                  # a picture too big to hold: check(rows) streamed, see usage.py
