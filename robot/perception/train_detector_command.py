"""``bin/train-detector``: regenerate the renders and retrain the segmentation net from scratch."""

from __future__ import annotations

import argparse
import sys

from robot.perception.detector_training import (
    DEFAULT_STEPS,
    REPORT_PATH,
    WEIGHTS_PATH,
    train_detector,
)


def main(argv: list[str] | None = None) -> int:
    """Run bin/train-detector."""
    parser = argparse.ArgumentParser(prog="train-detector", description=__doc__.split(": ", 1)[1])
    parser.add_argument("--seed", type=int, default=12, help="seeds renders and training")
    parser.add_argument("--images", type=int, default=640, help="training renders")
    parser.add_argument("--held-out", type=int, default=160, help="held-out renders")
    parser.add_argument("--steps", type=int, default=DEFAULT_STEPS, help="training steps")
    parser.add_argument("--threads", type=int, default=1, help="CPU threads")
    parser.add_argument("--device", choices=("cpu", "cuda"), help="default: CUDA when present")
    args = parser.parse_args(argv)
    report = train_detector(
        args.seed,
        args.images,
        args.held_out,
        args.steps,
        args.threads,
        args.device,
        log=lambda line: print(line, flush=True),
    )
    print(
        f"train-detector: mean object IoU {report['mean_object_iou']:.3f} on "
        f"{report['held_out_images']} held-out renders; {report['total_seconds']:.0f} s in all "
        f"(render {report['render_seconds']:.0f} s, train {report['train_seconds']:.0f} s, "
        f"{report['train_cpu_seconds']:.0f} s of CPU); "
        f"wrote {WEIGHTS_PATH} and {REPORT_PATH}",
        flush=True,
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
