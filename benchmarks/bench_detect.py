"""Detecting TA4TP inputs, every model on every dataset: ``python -m attacks.detect`` each.

``python benchmarks/bench_detect.py [--models grip trajectron] [--data apolloscape
sumo-6-6] [--cases 100] [--seed 0] [--threads 1]``

Writes each run to ``benchmarks/results/detection/<model>-<data>/`` (ROC PNGs, table,
``run.json``), prints the tables together and writes them to
``benchmarks/results/detection.{md,csv}``.
"""

from __future__ import annotations

import argparse
import csv

from cli_options import RESULTS, model_data_args


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    return model_data_args(__doc__, argv)


def _value(text: str) -> int | float | str:
    """A csv cell back as the number it was written from (or the text)."""
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def gather(args: argparse.Namespace) -> str:
    """The runs' tables as one, written to ``benchmarks/results/detection.{md,csv}``."""
    from attacks.detection_study import write_table

    rows = []
    for data in args.data:
        for model in args.models:
            with open(RESULTS / "detection" / f"{model}-{data}" / "detection.csv",
                      newline="") as handle:
                rows += [{k: _value(v) for k, v in row.items()} for row in csv.DictReader(handle)]
    heading = (f"# Detecting TA4TP inputs ({args.cases} test cases per model and dataset, "
               f"seed {args.seed}; per run: benchmarks/results/detection/<model>-<data>/)\n\n")
    return write_table(rows, RESULTS, "detection", heading)


def main(argv: list[str] | None = None) -> None:
    args = parse_args(argv)
    from attacks.detection_study import main as detect

    for data in args.data:
        for model in args.models:
            detect(["--model", model, "--data", data, "--cases", str(args.cases),
                    "--seed", str(args.seed), "--threads", str(args.threads),
                    "--out", str(RESULTS / "detection" / f"{model}-{data}")])
    print(gather(args))


if __name__ == "__main__":
    main()
