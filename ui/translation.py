"""The GUI's language: English, or Croatian (the lecture's), through Qt's translations.

Every GUI string goes through :func:`tr`. The Croatian strings live in
``ui/i18n/vislight_hr.ts`` (Qt Linguist's format, edited by hand or in ``pyside6-linguist``)
and ship compiled as ``vislight_hr.qm``: ``make translations`` runs ``pyside6-lupdate``
(new strings of the sources into the .ts) and ``pyside6-lrelease`` (the .qm).
:func:`install` loads it, with Qt's own Croatian strings (the buttons of standard
dialogs), into the application. The language is ``--lang`` when given,
else the system locale's when it is one of :data:`LANGUAGES`, else English.
"""

from __future__ import annotations

from pathlib import Path

from PySide6 import QtCore

LANGUAGES = ("en", "hr")
I18N_DIR = Path(__file__).resolve().parent / "i18n"
_state = {"lang": "en", "translators": []}


def tr(text: str) -> str:
    """Translate one GUI string (Qt's ``QCoreApplication.translate``, one context for all).

    Write the literal inside the call, ``tr("Open...")``, so that ``pyside6-lupdate`` finds
    it; a string chosen at run time is marked with ``QT_TR_NOOP("...")`` where it is written.
    """
    return QtCore.QCoreApplication.translate("", text)


def choose(lang: str | None = None) -> str:
    """The language to use: ``lang`` if given, else the system locale's, else ``"en"``."""
    if lang:
        return lang
    system = QtCore.QLocale.system().name().split("_")[0].lower()
    return system if system in LANGUAGES else "en"


def install(app: QtCore.QCoreApplication, lang: str | None = None) -> str:
    """Load the translations of ``lang`` (see :func:`choose`) into ``app``; return it.

    Installing again replaces the previous language.
    """
    lang = choose(lang)
    if lang not in LANGUAGES:
        raise ValueError(f"unknown language {lang!r}; expected one of {', '.join(LANGUAGES)}")
    QtCore.QLocale.setDefault(number_locale())
    for t in _state["translators"]:
        app.removeTranslator(t)
    _state["translators"] = []
    if lang != "en":
        ours = QtCore.QTranslator(app)
        if not ours.load(str(I18N_DIR / f"vislight_{lang}.qm")):
            raise FileNotFoundError(f"missing translation {I18N_DIR / f'vislight_{lang}.qm'}")
        qt = QtCore.QTranslator(app)
        qt_dir = QtCore.QLibraryInfo.path(QtCore.QLibraryInfo.LibraryPath.TranslationsPath)
        for t in (ours, qt) if qt.load(f"qtbase_{lang}", qt_dir) else (ours,):
            app.installTranslator(t)
            _state["translators"].append(t)
    _state["lang"] = lang
    return lang


def number_locale() -> QtCore.QLocale:
    """How every widget writes and reads numbers: a decimal point, no group separator.

    One convention in both languages and on every system locale, the one the scene files
    (TOML), the GLSL and the command line write: a Croatian machine's locale would have the
    spin boxes write ``0,5`` beside a lesson's ``k_d = (0.8, 0, 0)`` and a scene file's
    ``[0.8, 0.0, 0.0]``, and a vector of decimal commas, ``(0,8, 0, 0)``, reads two ways.
    """
    loc = QtCore.QLocale.c()
    loc.setNumberOptions(QtCore.QLocale.NumberOption.OmitGroupSeparator
                         | QtCore.QLocale.NumberOption.RejectGroupSeparator)
    return loc


def language() -> str:
    """The language installed last (``"en"`` before any)."""
    return _state["lang"]
