#!/usr/bin/env python3
"""LightLab's layout rules, checked on the source tree:
  - render/ includes nothing of editor/, ui/ or app/, nor GLFW or ImGui;
  - editor/ includes nothing of ui/ or app/, nor GLFW or ImGui;
  - ui/ includes nothing of app/ and makes no GL call;
  - no product source (render/, editor/, ui/, app/) reads a framebuffer binding or the viewport back
    from GL (glGet*v of GL_*FRAMEBUFFER_BINDING or GL_VIEWPORT): targets are passed explicitly and
    gl::ScopedTarget binds the previous one it is given; tests/ may read them to check that;
  - no include cycle among the project's own headers;
  - app/ files at most 400 lines: the programs hold only what a program itself does;
  - no class or struct with more than 25 data members (counted as the m_ names declared in its body);
  - no source file over 500 lines, and no function over 80 lines, unless a comment right above it
    says why ("Long function: ..." or "Over 80 lines: ...", and "Long file: ..." in the file's first
    comment). Function bodies are found by their closing brace at column 0: a heuristic that fits
    clang-format's layout of this tree.

usage: check_layout.py SOURCE_DIR     prints `N passed, N failed` last
"""
import re
import sys
from pathlib import Path

MAX_FILE_LINES = 500
MAX_FUNCTION_LINES = 80
MAX_APP_FILE_LINES = 400
MAX_DATA_MEMBERS = 25
CLASS_START = re.compile(r'^\s*(?:class|struct)\s+(\w+)[^;()]*\{\s*$')
MEMBER_NAME = re.compile(r'\bm_\w+(?=\s*(?:[;={\[,]|$))')
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.M)
GL_CALL = re.compile(r'\bgl[A-Z]\w*\s*\(')
BINDING_READ = re.compile(r'\bglGet(?:Integer|Integer64|Float|Double|Boolean)(?:i_)?v\s*\(\s*'
                          r'(GL_\w*FRAMEBUFFER_BINDING|GL_VIEWPORT)\b')
FUNC_START = re.compile(r'^[A-Za-z_][\w:<>,\s\*&~]*\([^;]*$')


def sources(root, folders):
    for folder in folders:
        for p in sorted((root / folder).rglob("*")):
            if p.suffix in (".cpp", ".hpp") and p.is_file():
                yield p


def strip_comments(text):
    text = re.sub(r'/\*.*?\*/', lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)
    return re.sub(r'//[^\n]*', "", text)


def long_functions(lines):
    """(name line, length) of functions defined at column 0 whose body passes the limit."""
    found = []
    i = 0
    while i < len(lines):
        line = lines[i]
        if FUNC_START.match(line) and not line.startswith(("namespace", "struct", "class", "enum", "#")):
            j = i
            while j < len(lines) and "{" not in lines[j] and ";" not in lines[j]:
                j += 1
            if j < len(lines) and "{" in lines[j] and lines[j].rstrip().endswith("{"):
                end = j + 1
                while end < len(lines) and lines[end].rstrip() != "}":
                    end += 1
                length = end - i + 1
                if length > MAX_FUNCTION_LINES:
                    found.append((i, length))
                i = end
        i += 1
    return found


def data_members(lines):
    """(class name, line, count) of each class or struct body: the m_ names declared at its own depth."""
    found = []
    for i, line in enumerate(lines):
        m = CLASS_START.match(line)
        if not m:
            continue
        depth, count = 1, 0
        for body in lines[i + 1:]:
            code = body.split("//")[0].rstrip()
            if depth == 1 and code.endswith((";", "}")) and "(" not in code.split("m_")[0]:
                count += len(MEMBER_NAME.findall(code))
            depth += body.count("{") - body.count("}")
            if depth <= 0:
                break
        found.append((m.group(1), i, count))
    return found


def justified(lines, index):
    k = index - 1
    while k >= 0 and (lines[k].startswith("//") or lines[k].startswith("template")):
        if "Long function:" in lines[k] or "over 80 lines" in lines[k].lower():
            return True
        k -= 1
    return False


def main():
    root = Path(sys.argv[1]).resolve()
    problems = []
    checks = 0
    app_headers = {p.name for p in (root / "app").glob("*.hpp")}
    ui_headers = {p.name for p in (root / "ui").glob("*.hpp")}
    editor_headers = {p.name for p in (root / "editor").glob("*.hpp")}

    for p in sources(root, ["render"]):
        checks += 1
        for _, inc in INCLUDE.findall(p.read_text()):
            name = inc.split("/")[-1]
            if inc.startswith(("imgui", "GLFW", "backends/")) or name in app_headers or name in ui_headers \
                    or name in editor_headers or inc.startswith(("ui/", "app/", "editor/")):
                problems.append("%s includes %s (render/ must not depend on the editor or the UI)" %
                                (p.relative_to(root), inc))
    for p in sources(root, ["editor"]):
        checks += 1
        for _, inc in INCLUDE.findall(p.read_text()):
            name = inc.split("/")[-1]
            if inc.startswith(("imgui", "GLFW", "backends/")) or name in app_headers or name in ui_headers \
                    or inc.startswith(("ui/", "app/")):
                problems.append("%s includes %s (editor/ must not depend on ui/, app/, GLFW or ImGui)" %
                                (p.relative_to(root), inc))
    for p in sources(root, ["ui"]):
        checks += 1
        text = p.read_text()
        for _, inc in INCLUDE.findall(text):
            if inc.split("/")[-1] in app_headers or inc.startswith("app/") or inc in ("gl.hpp", "GL/gl.h"):
                problems.append("%s includes %s (ui/ must not depend on app/ or GL)" % (p.relative_to(root), inc))
        for n, line in enumerate(strip_comments(text).splitlines(), 1):
            if GL_CALL.search(line):
                problems.append("%s:%d makes a GL call: %s" % (p.relative_to(root), n, line.strip()))

    for p in sources(root, ["render", "editor", "ui", "app"]):
        checks += 1
        text = strip_comments(p.read_text())
        for m in BINDING_READ.finditer(text):
            problems.append("%s:%d reads %s back from GL (pass the target explicitly; a "
                            "gl::ScopedTarget binds the previous one it is given)" %
                            (p.relative_to(root), text.count("\n", 0, m.start()) + 1, m.group(1)))

    # Include cycles among the project's headers, resolved by path relative to the including file or to
    # one of the module folders.
    folders = ["render", "editor", "ui", "app", "headless", "tests"]
    all_files = list(sources(root, folders))
    by_path = {p.resolve(): p for p in all_files}
    # render/'s headers are included by their bare names from each stage's folder.
    render_stages = sorted(d for d in (root / "render").iterdir() if d.is_dir())
    graph = {}
    for p in all_files:
        deps = []
        for kind, inc in INCLUDE.findall(p.read_text()):
            if kind != '"':
                continue
            for base in [p.parent] + [root / f for f in folders] + render_stages:
                cand = (base / inc).resolve()
                if cand in by_path:
                    deps.append(cand)
                    break
        graph[p.resolve()] = deps
    state = {}

    def visit(node, stack):
        state[node] = 1
        stack.append(node)
        for d in graph.get(node, []):
            if state.get(d) == 1:
                cycle = stack[stack.index(d):] + [d]
                problems.append("include cycle: " + " -> ".join(str(c.relative_to(root)) for c in cycle))
            elif d not in state:
                visit(d, stack)
        stack.pop()
        state[node] = 2

    for node in graph:
        checks += 1
        if node not in state:
            visit(node, [])

    for p in all_files:
        checks += 1
        lines = p.read_text().splitlines()
        head = "\n".join(lines[:8])
        if len(lines) > MAX_FILE_LINES and "Long file:" not in head and "over 500 lines" not in head.lower():
            problems.append("%s has %d lines (limit %d, or say why in a 'Long file:' comment at its top)" %
                            (p.relative_to(root), len(lines), MAX_FILE_LINES))
        if p.parts[len(root.parts)] == "app" and len(lines) > MAX_APP_FILE_LINES:
            problems.append("%s has %d lines (app/ files at most %d)" %
                            (p.relative_to(root), len(lines), MAX_APP_FILE_LINES))
        for name, index, count in data_members(lines):
            if count > MAX_DATA_MEMBERS:
                problems.append("%s:%d: %s has %d data members (limit %d)" %
                                (p.relative_to(root), index + 1, name, count, MAX_DATA_MEMBERS))
        for index, length in long_functions(lines):
            if not justified(lines, index):
                problems.append("%s:%d: a function of %d lines (limit %d, or a 'Long function:' comment)" %
                                (p.relative_to(root), index + 1, length, MAX_FUNCTION_LINES))

    for line in problems:
        print("FAIL " + line)
    print("%d passed, %d failed" % (checks - len(problems), len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
