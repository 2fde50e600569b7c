r"""Keep the GUI's translations in step with its sources (``make translations``).

    .venv/bin/python scripts/translations.py update    # new tr() strings into the .ts
    .venv/bin/python scripts/translations.py release   # compile the .ts into the shipped .qm
    .venv/bin/python scripts/translations.py missing   # list strings not yet translated
    .venv/bin/python scripts/translations.py fill=hr.tsv  # "en<TAB>hr" lines, \n for newlines

``update`` runs PySide6's ``pyside6-lupdate`` over every ``ui/**/*.py`` (without line
numbers, so a moved string changes nothing); ``release`` its ``pyside6-lrelease``.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
UI = ROOT / "ui"
TS = UI / "i18n" / "vislight_hr.ts"
QM = TS.with_suffix(".qm")


def tool(name: str) -> str:
    """A Qt tool PySide6 ships in its package folder (``lupdate``, ``lrelease``)."""
    import PySide6

    here = Path(PySide6.__file__).parent / name
    if here.exists():
        return str(here)
    found = shutil.which(f"pyside6-{name}") or shutil.which(name)
    if not found:
        raise SystemExit(f"error: {name} not found (it comes with PySide6)")
    return found


def sources() -> list[str]:
    """The GUI's Python files, relative to the repository."""
    return sorted(str(p.relative_to(ROOT)) for p in UI.rglob("*.py"))


def update(ts: Path = TS) -> None:
    """Add the sources' new strings to ``ts``; translations are kept.

    A string the sources no longer have stays in the file as ``vanished`` (lrelease leaves
    it out), and comes back translated when a source has it again: translations can be
    written before the code that shows them is merged.
    """
    subprocess.run([tool("lupdate"), "-locations", "none",
                    "-target-language", "hr_HR", *sources(), "-ts", str(ts)],
                   cwd=ROOT, check=True, stdout=subprocess.DEVNULL)


def release(ts: Path = TS, qm: Path = QM) -> None:
    """Compile ``ts`` into ``qm``, replacing the old file in one step.

    lrelease writes into a new file beside it, which then takes the old one's name: a
    running GUI has the old ``.qm`` mapped into memory (QTranslator maps the file), and
    rewriting that file in place under it can crash it with a signal.
    """
    tmp = qm.with_name(f".{qm.name}.{os.getpid()}.tmp")
    try:
        subprocess.run([tool("lrelease"), str(ts), "-qm", str(tmp)], check=True,
                       stdout=subprocess.DEVNULL)
        os.replace(tmp, qm)
    finally:
        tmp.unlink(missing_ok=True)


def messages(ts: Path = TS) -> dict[str, str | None]:
    """Source -> translation (None where unfinished) of the strings the sources use."""
    out = {}
    for m in ET.parse(ts).getroot().iter("message"):
        t = m.find("translation")
        if t is not None and t.get("type") in ("vanished", "obsolete"):
            continue
        done = t is not None and t.get("type") != "unfinished"
        out[m.findtext("source")] = (t.text or "") if done else None
    return out


def fill(mapping: dict[str, str], ts: Path = TS) -> int:
    """Write translations (source -> Croatian) into ``ts``; return how many were set.

    Strings no source has yet are added as ``vanished``: see :func:`update`.
    """
    tree = ET.parse(ts)
    n = 0
    seen = set()
    for m in tree.getroot().iter("message"):
        src = m.findtext("source")
        seen.add(src)
        if src in mapping:
            t = m.find("translation")
            t.text = mapping[src]
            if t.get("type") == "unfinished":
                t.attrib.pop("type")
            n += 1
    context = tree.getroot().find("context")
    for src in mapping.keys() - seen:  # not in the sources yet: kept for when it is
        m = ET.SubElement(context, "message")
        ET.SubElement(m, "source").text = src
        ET.SubElement(m, "translation", type="vanished").text = mapping[src]
        n += 1
    text = ET.tostring(tree.getroot(), encoding="unicode")
    ts.write_text('<?xml version="1.0" encoding="utf-8"?>\n<!DOCTYPE TS>\n' + text + "\n",
                  encoding="utf-8")
    return n


def main(argv: list[str]) -> int:
    """Run the subcommands given."""
    for cmd in argv or ["update", "release"]:
        if cmd == "update":
            update()
        elif cmd == "release":
            release()
        elif cmd.startswith("fill="):
            # fill=FILE.tsv: lines "English<TAB>Croatian"
            rows = Path(cmd[5:]).read_text(encoding="utf-8").splitlines()
            pairs = {a.replace("\\n", "\n"): b.replace("\\n", "\n")
                     for a, b in (r.split("\t", 1) for r in rows if "\t" in r)}
            print(f"{fill(pairs)} translations set", file=sys.stderr)
        elif cmd == "missing":
            missing = [s for s, t in messages().items() if t is None]
            print("\n".join(missing))
            print(f"{len(missing)} untranslated", file=sys.stderr)
        else:
            raise SystemExit(f"error: unknown command {cmd!r}; expected update, release, missing")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
