"""One hostile case: what to run and what the contract expects of it."""


class Case:
    def __init__(self, name, args, expect, names=None, reason=None, output=None, keep_previous=True,
                 max_seconds=60, max_mb=2048, lit=None, kill_after=None, editor_args=None, check=None,
                 max_line=600, preexec=None):
        self.name = name
        self.args = args                # lightlab-render's arguments
        self.expect = expect            # exit code: 0 (a PNG), 1 (bad input), 2 (usage)
        self.names = names              # text the error line must contain (usually the file's name)
        self.reason = reason            # more text the error line must contain
        self.output = output            # the -o path, checked after the run
        self.keep_previous = keep_previous  # write a valid PNG there first; a failure must keep it
        self.max_seconds = max_seconds
        self.max_mb = max_mb
        self.lit = lit                  # (background rgb, minimum covered fraction, ambient floor 0-255)
        self.kill_after = kill_after    # seconds after which the run is killed with SIGKILL
        self.editor_args = editor_args  # also open these in the editor (None: not an editor case)
        self.check = check              # extra check(rc, stderr, work) -> problem text or None
        self.max_line = max_line
        self.preexec = preexec          # run in the child before exec (limits, signal dispositions)
