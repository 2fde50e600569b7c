"""What one window does with files, without Qt: open, new, save, recent files, recovery.

The GUI's main window is a thin Qt skin over :class:`~vislight.session.files.FileSession`:
the dialogs (the unsaved-work question, a file chooser for Save As) are callbacks, so every
rule about not losing work is tested here without a window (``tests/test_file_session.py``).
"""

from vislight.session.files import FileSession, Opened, Question, RecentFiles

__all__ = ["FileSession", "Opened", "Question", "RecentFiles"]
