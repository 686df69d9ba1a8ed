"""argparse ``type=`` converters shared by the ``ffcore`` subcommands (cli.py, campaign.py): one
message per kind of bad value, so every command words it the same way."""
import argparse
import math
from typing import Callable


def integer(text: str) -> int:
    """An integer, or "invalid integer: 'text'"."""
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError("invalid integer: %r" % text) from None


def int_at_least(minimum: int) -> Callable[[str], int]:
    """A converter to an integer >= ``minimum`` ("must be >= minimum, got v" otherwise)."""
    def convert(text: str) -> int:
        value = integer(text)
        if value < minimum:
            raise argparse.ArgumentTypeError("must be >= %d, got %d" % (minimum, value))
        return value
    return convert


def real(text: str) -> float:
    """A float, or "invalid number: 'text'"."""
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError("invalid number: %r" % text) from None


def positive_real(text: str) -> float:
    """A finite float > 0."""
    value = real(text)
    if not (math.isfinite(value) and value > 0.0):
        raise argparse.ArgumentTypeError("must be a finite number > 0, got %r" % text)
    return value
