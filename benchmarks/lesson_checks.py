"""How long the Lessons dock takes to re-check a lesson's tasks after an edit.

    .venv/bin/python benchmarks/lesson_checks.py

For every task: its solution edits applied through the document, then every task of the
lesson checked (what the dock does 120 ms after the edits stop); the median of 5 runs,
and the slowest lesson.
"""

from __future__ import annotations

import statistics
import time

from vislight.lessons import load_lessons
from vislight.scene import SceneDocument


def main() -> None:
    worst = (0.0, "")
    for lesson in load_lessons():
        times = []
        for task in lesson.tasks:
            doc = SceneDocument(lesson.scene())
            for key, value in task.solution:
                doc.set(key, value)
            runs = []
            for _ in range(5):
                t0 = time.perf_counter()
                cache: dict = {}
                for t in lesson.tasks:
                    t.met(doc.scene, cache)
                runs.append(time.perf_counter() - t0)
            times.append(statistics.median(runs) * 1000)
        print(f"{lesson.number:2d} {lesson.id:22s} {max(times):7.1f} ms (slowest task state)")
        worst = max(worst, (max(times), lesson.id))
    print(f"slowest: {worst[1]} {worst[0]:.1f} ms")


if __name__ == "__main__":
    main()
