"""Lessons: the lecture step by step, each a scene, a text, a live formula and tasks.

Qt-free: the GUI's Lessons dock (``vislight_ui.lessons``) shows them; the checks are
evaluated on the scene document alone.
"""

from vislight.lessons.checks import Check, compare, parse_check
from vislight.lessons.formula import fill, formula_values
from vislight.lessons.model import (
    LANGUAGES,
    LESSONS_DIR,
    Lesson,
    Task,
    lesson_by_number,
    lesson_files,
    load_lesson,
    load_lessons,
)
from vislight.lessons.quantities import QUANTITIES, light_at, light_at_view_point, view_point

__all__ = [
    "LANGUAGES", "LESSONS_DIR", "QUANTITIES", "Check", "Lesson", "Task", "compare", "fill",
    "formula_values", "lesson_by_number", "lesson_files", "light_at", "light_at_view_point",
    "load_lesson", "load_lessons", "parse_check", "view_point",
]
