"""Wrap the GUI's user-visible string literals in ``tr()``: a refactoring helper.

    python scripts/wrap_tr.py ui/main_window.py ui/panels/scene.py ...

String literals passed to the Qt calls that show text (``QLabel("...")``,
``setToolTip("...")``, ``addRow("...", w)``, ``addMenu``, the main window's ``_action(menu,
"...")``, message boxes, file dialog titles...) become ``tr("...")``, and ``from
vislight_ui.translation import tr`` is added; run ``ruff check --select I --fix`` after it.
f-strings and strings chosen at run time are left for a person (``tr("... {0}").format(x)``,
``QT_TR_NOOP``); ``make translations`` then lists what the .ts lacks.
"""
import ast
import sys
from pathlib import Path

# callee name -> positional indices of visible strings
TARGETS = {
    "QLabel": [0], "QCheckBox": [0], "QPushButton": [0], "QGroupBox": [0], "QRadioButton": [0],
    "QToolButton": [], "QAction": [0], "mono_label": [0],
    "setToolTip": [0], "setText": [0], "setTitle": [0], "setPlaceholderText": [0],
    "setWindowTitle": [0], "showMessage": [0], "addMenu": [0], "addRow": [0], "addTab": [1],
    "_action": [1], "question": [1, 2], "about": [1, 2], "warning": [1, 2], "information": [1, 2],
    "critical": [1, 2], "getOpenFileName": [1, 3], "getSaveFileName": [1, 3],
    "getExistingDirectory": [1], "setStatusTip": [0], "setWhatsThis": [0], "addSection": [0],
    "setSuffix": [], "setPrefix": [], "setSpecialValueText": [0], "QDockWidget": [],
}
SKIP_EXACT = {"vislight", ""}


def callee(node: ast.Call) -> str | None:
    """The called function's name (``f`` of ``a.b.f(...)``)."""
    f = node.func
    if isinstance(f, ast.Attribute):
        return f.attr
    if isinstance(f, ast.Name):
        return f.id
    return None


def spans(src: str) -> list[tuple[int, int, int, int]]:
    """Where the literals to wrap are: (line, column, end line, end column)."""
    tree = ast.parse(src)
    out = []
    for node in ast.walk(tree):
        if not isinstance(node, ast.Call):
            continue
        name = callee(node)
        if name not in TARGETS or name == "tr":
            continue
        for i in TARGETS[name]:
            if i < len(node.args):
                a = node.args[i]
                if isinstance(a, ast.Constant) and isinstance(a.value, str) and a.value.strip() \
                        and a.value not in SKIP_EXACT:
                    out.append((a.lineno, a.col_offset, a.end_lineno, a.end_col_offset))
        for kw in node.keywords:
            if kw.arg in ("text", "toolTip", "title") and isinstance(kw.value, ast.Constant) \
                    and isinstance(kw.value.value, str):
                a = kw.value
                out.append((a.lineno, a.col_offset, a.end_lineno, a.end_col_offset))
    return out


def wrap(path: Path) -> int:
    """Wrap the literals of one file in place; return how many."""
    src = path.read_text(encoding="utf-8")
    lines = src.splitlines(keepends=True)
    sp = sorted(set(spans(src)), reverse=True)
    for l0, c0, l1, c1 in sp:
        # columns are utf-8 byte offsets in ast
        def pos(line, col):
            b = lines[line - 1].encode("utf-8")
            return len(b[:col].decode("utf-8"))
        if l0 == l1:
            s = lines[l0 - 1]
            a, b = pos(l0, c0), pos(l1, c1)
            lines[l0 - 1] = s[:a] + "tr(" + s[a:b] + ")" + s[b:]
        else:
            s0 = lines[l0 - 1]
            a = pos(l0, c0)
            lines[l0 - 1] = s0[:a] + "tr(" + s0[a:]
            s1 = lines[l1 - 1]
            b = pos(l1, c1)
            lines[l1 - 1] = s1[:b] + ")" + s1[b:]
    new = "".join(lines)
    if sp and "from vislight_ui.translation import tr" not in new:
        # after the last "from vislight_ui" import, else before the first "from vislight." import
        out = new.splitlines(keepends=True)
        idx = None
        for i, line in enumerate(out):
            if line.startswith("from vislight_ui") or line.startswith("from PySide6"):
                idx = i
        if idx is None:
            for i, line in enumerate(out):
                if line.startswith("from ") or line.startswith("import "):
                    idx = i
        # skip continuation lines of a parenthesised import
        while idx is not None and out[idx].rstrip().endswith("(") or (
                idx is not None and idx + 1 < len(out) and out[idx + 1].startswith("    ")):
            idx += 1
            if out[idx].startswith(")"):
                break
        out.insert(idx + 1, "from vislight_ui.translation import tr\n")
        new = "".join(out)
    ast.parse(new)
    path.write_text(new, encoding="utf-8")
    return len(sp)


if __name__ == "__main__":
    total = 0
    for p in sys.argv[1:]:
        n = wrap(Path(p))
        total += n
        print(f"{p}: {n}")
    print("total", total)
