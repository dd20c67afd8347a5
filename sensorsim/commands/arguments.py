"""What every subcommand shares: a parser whose errors are one line, and argument types.

Bad arguments end the program with exit code 2 and one line on stderr,
``sensorsim: error: KEY: problem``, never a usage block or a traceback.
"""

from __future__ import annotations

import argparse
import re
import sys

from sensorsim.errors import InvalidInputError


class OneLineParser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line naming the argument (exit code 2, as argparse)."""

    def error(self, message: str) -> None:  # type: ignore[override]
        message = re.sub(r"^argument ([^:]+): ", r"\1: ", message)
        sys.stderr.write(f"sensorsim: error: {message}\n")
        raise SystemExit(2)


def positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be a positive integer, got {text!r}")
    return value


def positive_int_list(text: str) -> tuple[int, ...]:
    """``"1,2"`` -> (1, 2): comma-separated positive integers, each once, in the order given."""
    counts = []
    for part in text.split(","):
        try:
            counts.append(positive_int(part.strip()))
        except argparse.ArgumentTypeError:
            raise argparse.ArgumentTypeError(f"must be positive integers separated by commas, got {text!r}") from None
    return tuple(dict.fromkeys(counts))


def seed(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        value = -1
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be a non-negative integer, got {text!r}")
    return value


def numbers(text: str) -> list[float]:
    """``"x,y,z"`` or ``"x,y,z,qx,qy,qz,qw"`` as floats (checked for count and finiteness)."""
    parts = [part.strip() for part in text.split(",")]
    try:
        values = [float(part) for part in parts]
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be comma-separated numbers x,y,z[,qx,qy,qz,qw], got {text!r}") from None
    if len(values) not in (3, 7):
        raise argparse.ArgumentTypeError(
            f"must be x,y,z or x,y,z,qx,qy,qz,qw (3 or 7 numbers), got {len(values)} in {text!r}"
        )
    if not all(v == v and abs(v) != float("inf") for v in values):
        raise argparse.ArgumentTypeError(f"must be finite numbers, got {text!r}")
    return values


def name_list(text: str) -> list[str]:
    return [name.strip() for name in text.split(",") if name.strip()]


def join_negative_values(argv: list[str], options: tuple[str, ...]) -> list[str]:
    """``--pose -1,2,3`` as ``--pose=-1,2,3``: argparse would take ``-1,2,3`` for an option."""
    out: list[str] = []
    skip = False
    for position, item in enumerate(argv):
        if skip:
            skip = False
            continue
        following = argv[position + 1] if position + 1 < len(argv) else None
        if item in options and following is not None and re.match(r"^-[\d.]", following):
            out.append(f"{item}={following}")
            skip = True
        else:
            out.append(item)
    return out


def renamed(error: InvalidInputError, old: str, new: str) -> InvalidInputError:
    """``error`` with its field ``old`` (or ``old.*``) named ``new`` instead (CLI names for library fields)."""
    field = error.field
    if field is None:
        return error
    if field == old:
        return InvalidInputError(new, error.message)
    if field.startswith(old + "."):
        return InvalidInputError(new + field[len(old) :], error.message)
    return error
