"""POV-Ray's animation: which frames an options set renders, each frame's clock, its file name.

POV-Ray 3.7 renders a still image unless the initial and final frame
options, as given, are other than both 0 (unset) or both 1
(``vfe/vfe.cpp``); ``+KFF0`` is therefore a still.  Otherwise
(``source/frontend/animationprocessing.cpp``): the initial frame is at
least 0 (default 1), the final frame at least the initial one (default 1),
and with ``+KC`` (cyclic) one more, so the last frame rendered stops one
short of the final clock.  ``clock_delta`` is the clock span over the frame
span (``+KFI5 +KFF2`` is one frame with an infinite delta and a NaN clock,
as POV-Ray gives it); frame *f*'s clock is
``initial_clock + (f - initial_frame) * clock_delta``.  A subset
(``+SF``/``+EF``) below 1 is a fraction of the frame count, truncated,
otherwise a frame number; the start is at least the initial frame and the
end at least the start.  Frames run from the start in steps of
``Frame_Step`` while they stay within the end; the first is always drawn.
File names get the frame number in as many digits as the final frame has
(``name01.png`` of ten frames), written over the name's end.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace
from pathlib import Path

from sdl.clock import STILL, SceneClock, single, streamed


@dataclass(frozen=True)
class AnimationOptions:
    """The animation options as given (None: not given), before POV-Ray's rules apply."""

    initial_frame: int | None = None
    final_frame: int | None = None
    initial_clock: float | None = None
    final_clock: float | None = None
    cyclic: bool = False
    subset_start: float | None = None   # a fraction below 1, otherwise a frame number
    subset_end: float | None = None
    frame_step: int | None = None
    clock: float | None = None          # +K: a still image's clock

    @property
    def is_animation(self) -> bool:
        """Whether POV-Ray renders these options as an animation (see the module docstring)."""
        given = (self.initial_frame or 0, self.final_frame or 0)
        return given not in ((0, 0), (1, 1))

    def ini_lines(self) -> list[str]:
        """The INI lines that give POV-Ray these options."""
        keys = (("Initial_Frame", self.initial_frame), ("Final_Frame", self.final_frame),
                ("Initial_Clock", self.initial_clock), ("Final_Clock", self.final_clock),
                ("Subset_Start_Frame", self.subset_start), ("Subset_End_Frame", self.subset_end),
                ("Frame_Step", self.frame_step), ("Clock", self.clock))
        lines = [f"{key}={value:.17g}" for key, value in keys if value is not None]
        return lines + (["Cyclic_Animation=on"] if self.cyclic else [])


@dataclass(frozen=True)
class Frame:
    """One frame to render: its number (None for a still image) and its clock values."""

    number: int | None
    clock: SceneClock


@dataclass(frozen=True)
class FramePlan:
    """The frames an options set renders, and the digit count of their file names."""

    frames: tuple[Frame, ...]
    digits: int            # 0 for a still image

    @property
    def is_animation(self) -> bool:
        return self.digits > 0

    def frame(self, number: int) -> Frame:
        """The planned frame numbered ``number``; KeyError when it is not planned."""
        for f in self.frames:
            if f.number == number:
                return f
        raise KeyError(number)


def _subset_frame(value: float, frame_count: int) -> int:
    """A subset start or end as a frame number (POV-Ray truncates toward zero)."""
    value = max(single(value), 0.0)
    return int(value) if value == 0.0 or value >= 1.0 else int(single(frame_count * value))


def plan(options: AnimationOptions) -> FramePlan:
    """The frames POV-Ray renders for ``options``, in order, with their clocks."""
    if not options.is_animation:
        if options.clock is None:
            return FramePlan((Frame(None, STILL),), 0)
        return FramePlan((Frame(None, SceneClock(clock=single(options.clock), clock_on=1.0)),), 0)
    initial = max(options.initial_frame if options.initial_frame is not None else 1, 0)
    final = max(options.final_frame if options.final_frame is not None else 1, initial)
    initial_clock = single(options.initial_clock if options.initial_clock is not None else 0.0)
    final_clock = single(options.final_clock if options.final_clock is not None else 1.0)
    step = max(options.frame_step if options.frame_step is not None else 1, 1)
    if options.cyclic:
        final += 1
    count = final - initial + 1
    start = initial if options.subset_start is None else \
        max(_subset_frame(options.subset_start, count), initial)
    if options.subset_end is None:
        end = final - 1 if options.cyclic else final
    else:
        end = max(_subset_frame(options.subset_end, count), start)
    delta = _divide(final_clock - initial_clock, final - initial)
    declared = dict(clock_delta=streamed(delta), initial_frame=streamed(initial),
                    final_frame=streamed(final), initial_clock=streamed(initial_clock),
                    final_clock=streamed(final_clock))
    frames, number = [], start
    while True:
        clock = single(delta * (number - initial) + initial_clock)
        frames.append(Frame(number, SceneClock(clock=clock, clock_on=1.0,
                                               frame_number=streamed(number), **declared)))
        if number + step > end:
            break
        number += step
    return FramePlan(tuple(frames), len(str(final)))


def _divide(span: float, frames: int) -> float:
    """``span / frames`` as C's doubles divide: by zero gives an infinity or a NaN."""
    if frames:
        return span / frames
    return math.copysign(math.inf, span) if span else math.nan


def numbered(path: Path, extension: str, number: int | None, digits: int) -> Path:
    """A still image's file name ``path`` (ending in ``extension``) made frame ``number``'s:
    ``digits`` zeros appended to the name, the number written over their end."""
    if number is None or digits <= 0:
        return path
    name = path.name
    stem = name[:-len(extension)] if extension and name.endswith(extension) else name
    chars = list(stem + "0" * digits)
    i, n = len(chars) - 1, number
    while n > 0 and i >= 0:
        chars[i] = str(n % 10)
        n //= 10
        i -= 1
    return path.with_name("".join(chars) + extension)


def chosen_frames(frame_plan: FramePlan, spec: str | None, *, spread: int | None = None
                  ) -> list[Frame]:
    """The frames of ``frame_plan`` to compare: all of them, those listed in ``spec``
    (``"1,5,10"``), or ``spread`` of them evenly from first to last (first, middle, last for 3).

    Raises ValueError for a malformed list or a frame the plan does not render.
    """
    frames = list(frame_plan.frames)
    if spec:
        if not frame_plan.is_animation:
            raise ValueError("--frames needs an animation (+KFI/+KFF or Initial_Frame/"
                             "Final_Frame)")
        chosen = []
        for word in spec.split(","):
            try:
                number = int(word)
            except ValueError:
                raise ValueError(f"--frames: {word.strip()!r} is not a frame number") from None
            try:
                chosen.append(frame_plan.frame(number))
            except KeyError:
                planned = [f.number for f in frames]
                raise ValueError(f"--frames: frame {number} is not rendered by these options "
                                 f"(frames {_ranges(planned)})") from None
        return chosen
    if spread is not None and 0 < spread < len(frames):
        if spread == 1:
            return [frames[0]]
        picks = sorted({int(i * (len(frames) - 1) / (spread - 1) + 0.5) for i in range(spread)})
        return [frames[i] for i in picks]
    return frames


def _ranges(numbers: list[int]) -> str:
    if len(numbers) <= 4:
        return ", ".join(map(str, numbers))
    return f"{numbers[0]}, {numbers[1]} ... {numbers[-1]}"


def single_frame(options: AnimationOptions, number: int) -> AnimationOptions:
    """``options`` narrowed to frame ``number`` alone: the same clock values, one frame (how
    POV-Ray is asked for one frame of an animation: ``+SF`` = ``+EF`` = the frame)."""
    return replace(options, subset_start=float(number), subset_end=float(number), frame_step=None)


def notes(options: AnimationOptions) -> list[str]:
    """What a user may not expect of these options, in words (POV-Ray says nothing)."""
    frame_plan = plan(options)
    if frame_plan.is_animation and math.isnan(frame_plan.frames[0].clock.clock):
        return [f"frame {frame_plan.frames[0].number} is the animation's only frame (the final "
                "frame is not after the initial one): its clock is NaN and clock_delta "
                "infinite, as POV-Ray makes them"]
    return []
