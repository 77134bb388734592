"""``bin/fuzz-lcm``: a hostile publisher that sends bad traffic on every channel of the stack."""

from __future__ import annotations

import argparse
import json
import re
import sys
import time
from collections import Counter
from collections.abc import Callable
from pathlib import Path

import lcm

from lcmtypes import channels
from lcmtypes.connection import LcmUnavailableError, lcm_url, open_lcm
from robot.fuzz.hostile_traffic import KINDS, HostileTraffic

# replays are taken from what the stack itself sends during the capture
CAPTURE_PER_CHANNEL = 50
CAPTURE_MAX_BYTES = 64 << 10


def capture(
    handles: list[lcm.LCM], duration_s: float, monotonic: Callable[[], float] = time.monotonic
) -> list[tuple[int, str, bytes]]:
    """(network index, channel, bytes) of the traffic heard for ``duration_s``."""
    kept: list[tuple[int, str, bytes]] = []
    per_channel: Counter[tuple[int, str]] = Counter()
    subscriptions = []
    for index, handle in enumerate(handles):

        def keep(channel: str, data: bytes, index: int = index) -> None:
            key = (index, channel)
            if per_channel[key] < CAPTURE_PER_CHANNEL and len(data) <= CAPTURE_MAX_BYTES:
                per_channel[key] += 1
                kept.append((index, channel, bytes(data)))

        subscriptions.append((handle, handle.subscribe(".*", keep)))
    end_s = monotonic() + duration_s
    while monotonic() < end_s:
        for handle in handles:
            handle.handle_timeout(10)
    for handle, subscription in subscriptions:
        handle.unsubscribe(subscription)
    return kept


def main(argv: list[str] | None = None) -> int:
    """Run bin/fuzz-lcm."""
    parser = argparse.ArgumentParser(
        prog="fuzz-lcm",
        description=(
            "Publish hostile traffic on every channel the stack subscribes to: random bytes, "
            "the right fingerprint with garbage or truncated bodies, corrupted (negative) "
            "lengths, oversized messages, valid messages full of NaN, infinities and "
            "out-of-range values, messages of the wrong type, and replays of captured traffic. "
            "Run it only on a network of your own (a private network namespace)."
        ),
    )
    parser.add_argument("--seconds", type=float, default=10.0, help="how long to fuzz [s]")
    parser.add_argument("--rate", type=float, default=1000.0, help="messages per second [Hz]")
    parser.add_argument(
        "--channels", default=".*", help="regular expression of the channels to fuzz"
    )
    parser.add_argument("--seed", type=int, default=0, help="random seed")
    parser.add_argument(
        "--url",
        action="append",
        help="an LCM URL to fuzz (repeat for several networks; default LCM_DEFAULT_URL)",
    )
    parser.add_argument(
        "--capture", type=float, default=1.0, help="seconds of traffic captured for replays [s]"
    )
    parser.add_argument(
        "--kinds", default=",".join(KINDS), help=f"comma-separated kinds (default all: {KINDS})"
    )
    parser.add_argument(
        "--report",
        type=Path,
        help="write what was sent to this JSON file: per URL, channel and kind, and the rate",
    )
    args = parser.parse_args(argv)
    if not args.seconds > 0.0 or not args.rate > 0.0:
        parser.error("--seconds and --rate must be positive")
    try:
        pattern = re.compile(args.channels)
    except re.error as error:
        parser.error(f"--channels {args.channels!r} is not a regular expression: {error}")
    chosen = {c: t for c, t in channels.CHANNEL_TYPES.items() if pattern.fullmatch(c)}
    if not chosen:
        parser.error(
            f"--channels {args.channels!r} matches no channel; known: "
            + ", ".join(sorted(channels.CHANNEL_TYPES))
        )
    urls = args.url or [lcm_url()]
    try:
        handles = [open_lcm(url) for url in urls]
    except LcmUnavailableError as error:
        print(f"fuzz-lcm: {error}", file=sys.stderr)
        return 1
    captured = capture(handles, args.capture) if args.capture > 0 else []
    replayable = [(c, d) for _, c, d in captured if c in chosen]
    network_of = {(c, d): i for i, c, d in captured}
    try:
        traffic = HostileTraffic(
            chosen, seed=args.seed, captured=replayable, kinds=args.kinds.split(",")
        )
    except ValueError as error:
        parser.error(str(error))
    print(
        f"fuzz-lcm: {len(chosen)} channels on {', '.join(urls)} at {args.rate:g} Hz for "
        f"{args.seconds:g} s (seed {args.seed}, {len(replayable)} captured messages to replay)",
        flush=True,
    )
    sent: Counter[str] = Counter()
    sent_to: Counter[tuple[int, str, str]] = Counter()
    period_s = 1.0 / args.rate
    start_s = next_s = time.monotonic()
    end_s = start_s + args.seconds
    while next_s < end_s:
        message = traffic.next()
        if message.kind == "replay":
            index = network_of.get((message.channel, message.data), 0)
        else:
            index = traffic.random.randrange(len(handles))
        handles[index].publish(message.channel, message.data)
        sent[message.kind] += 1
        sent_to[(index, message.channel, message.kind)] += 1
        next_s += period_s
        delay_s = next_s - time.monotonic()
        if delay_s > 0:
            time.sleep(delay_s)
    elapsed_s = time.monotonic() - start_s
    total = sum(sent.values())
    print(
        f"fuzz-lcm: sent {total} messages in {elapsed_s:.1f} s ({total / elapsed_s:.0f} Hz): "
        + ", ".join(f"{kind} {sent[kind]}" for kind in KINDS if sent[kind]),
        flush=True,
    )
    if args.report is not None:
        report: dict[str, dict[str, dict[str, int]]] = {url: {} for url in urls}
        for (index, channel, kind), count in sorted(sent_to.items()):
            report[urls[index]].setdefault(channel, {})[kind] = count
        args.report.write_text(
            json.dumps(
                {"seconds": elapsed_s, "rate_hz": total / elapsed_s, "sent": report}, indent=1
            )
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
