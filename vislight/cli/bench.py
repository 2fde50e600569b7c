"""``vislight bench``: the speed-against-accuracy sweep, its tables and charts."""

from __future__ import annotations

import argparse
import json


def add_arguments(p: argparse.ArgumentParser) -> None:
    """Arguments of ``vislight bench``."""
    p.add_argument("--quick", action="store_true",
                   help="a small sweep (under two minutes): 4 resolutions, 240x180")
    p.add_argument("-o", "--out", "--output", dest="out", default="out/bench", metavar="DIR",
                   help="output folder (default out/bench)")
    p.add_argument("--size", metavar="WxH", help="window size (default 400x300, quick 240x180)")
    p.add_argument("--frames", type=int, help="frames per point (first + median of the rest)")
    p.add_argument("--tolerance", type=float, default=8.0,
                   help="failure map: the error to meet, in 1/255 (default 8)")
    p.add_argument("--metric", choices=("mean", "p99", "max"), default="max",
                   help="failure map: which error figure must meet it (default max: a "
                        "missed highlight shows there)")
    p.add_argument("--json", action="store_true", help="print a JSON summary at the end")


def run(args: argparse.Namespace) -> int:
    """Run the sweep with a progress bar; write results and charts."""
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TimeElapsedColumn

    from vislight.cli.common import parse_size
    from vislight.cli.limits import BENCH_FRAMES, TOLERANCE, check_at_most, check_memory
    from vislight.core.errors import VislightError
    from vislight.core.outputs import OutputPlan, check_output_dir
    from vislight.lab.bench import BenchConfig, output_files, run_bench, write_results
    from vislight.lab.bench_charts import write_charts

    check_output_dir(args.out, "-o")
    cfg = BenchConfig.quick() if args.quick else BenchConfig()
    if args.size:
        w, h = parse_size(args.size)
        if not (16 <= w <= 8192 and 16 <= h <= 8192):
            raise VislightError("expected 16..8192 pixels a side", "--size")
        cfg.size = (w, h)
    if args.frames is not None:
        if args.frames < 2:
            raise VislightError("expected at least 2 frames (first + median)", "--frames")
        check_at_most(args.frames, "--frames", BENCH_FRAMES, "frames")
        cfg.frames = args.frames
    if not args.tolerance > 0:
        raise VislightError("expected a tolerance > 0", "--tolerance")
    check_at_most(args.tolerance, "--tolerance", TOLERANCE)
    check_memory(cfg.size, "--size", reference=True)
    cfg.tolerance, cfg.metric = args.tolerance, args.metric
    # every table and chart checked now, not found broken after a sweep of minutes
    plan = OutputPlan(output_files(args.out), option="-o")
    console = Console(stderr=True)
    with Progress("[progress.description]{task.description}", BarColumn(),
                  MofNCompleteColumn(), TimeElapsedColumn(), console=console,
                  transient=False) as prog:
        task = prog.add_task("bench", total=cfg.points())
        result = run_bench(cfg, progress=lambda: prog.advance(task))
    plan.check()  # again: the folder may have changed during the sweep
    with plan.writing():  # a full disk, a signal: none of this run's files is left
        files = write_results(result, args.out)
        files.update(write_charts(result, args.out))
    summary = {"points": len(result.rows), "seconds": round(result.seconds, 1),
               "renderer": result.versions.get("renderer", ""), "files": files}
    if args.json:
        print(json.dumps(summary))
    else:
        print(f"{len(result.rows)} points in {result.seconds:.1f} s "
              f"({result.versions.get('renderer', '')})")
        for name, path in files.items():
            print(f"  {name:20s} {path}")
    return 0
