"""A fixed delay of k steps (sensing and actuation delays, paper sec. V)."""

from __future__ import annotations

from collections import deque
from typing import Generic, TypeVar

T = TypeVar("T")


class DelayLine(Generic[T]):
    """``push(x)`` returns the value pushed ``steps`` calls ago (the first value until then)."""

    def __init__(self, steps: int) -> None:
        if steps < 0:
            raise ValueError("a delay cannot be negative")
        self.steps = steps
        self._buffer: deque[T] = deque(maxlen=steps + 1)

    def reset(self) -> None:
        self._buffer.clear()

    def push(self, value: T) -> T:
        if not self._buffer:
            self._buffer.extend([value] * (self.steps + 1))
        else:
            self._buffer.append(value)
        return self._buffer[0]


def delay_steps(delay_s: float, step_length_s: float) -> int:
    """A delay in whole steps (rounded to the nearest step)."""
    return int(round(delay_s / step_length_s))
