"""Progress of a running LIGGGHTS cooling run, for the rule's log: read from its thermo output."""

import logging
import re
import time

logger = logging.getLogger(__name__)

__all__ = ["Progress", "PROGRESS_INTERVAL"]

#: Seconds between two progress lines in the log (and one at the end).
PROGRESS_INTERVAL = 30.0
# in.hcs: thermo_style custom step atoms ke v_done (samples finished) and the fastest speed it makes current
_NUMBER = r"\s+([-+0-9.eE]+)"
_THERMO = re.compile(r"^\s*(\d+)\s+(\d+)" + _NUMBER * 2 + r"(?:\s+\S+)+\s*$")


def _duration(seconds):
    minutes, s = divmod(int(round(seconds)), 60)
    hours, m = divmod(minutes, 60)
    return f"{hours} h {m} min" if hours else (f"{m} min {s} s" if m else f"{s} s")


class Progress:
    """Called with each stdout line of LIGGGHTS; writes a line such as

    ``progress: 45.0 % (sample 108 of 240, step 1100000), t = 27.0 tau_c(0), T/T0 = 0.301,
    4.6e+07 particle-steps/s, about 1 min 3 s left``

    to this module's logger at most every ``interval`` seconds and at the last step.  T/T0 = 2 KE / (N d T0), from the
    thermo column ke (the total translational kinetic energy, LIGGGHTS si units, not normalised).  The time
    left assumes the samples to come take as long as those so far (with the adaptive step they take less).
    """

    def __init__(self, setup, interval=PROGRESS_INTERVAL, clock=time.monotonic):
        self.setup, self.interval, self.clock = setup, interval, clock
        self.start = self.last = None

    def __call__(self, line):
        match = _THERMO.match(line)
        if not match:
            return
        step, atoms, ke, sample = int(match.group(1)), int(match.group(2)), float(match.group(3)), float(match.group(4))
        now = self.clock()
        if self.start is None:
            self.start = self.last = (now, step, sample)
            return
        s = self.setup
        if now - self.last[0] < self.interval and sample < s.samples:
            return
        self.last = (now, step, sample)
        elapsed, done = now - self.start[0], sample - self.start[2]
        rate = (step - self.start[1]) * atoms / elapsed if elapsed > 0 else float("nan")
        left = (s.samples - sample) * elapsed / done if done > 0 else float("nan")
        T = 2 * ke / (atoms * s.dimension * s.T0)
        logger.info(
            f"progress: {100 * sample / s.samples:.1f} % (sample {sample:.0f} of {s.samples}, step {step}), t = "
            f"{sample * s.sample_time / s.tauc0:.1f} tau_c(0), T/T0 = {T:.4g}, {rate:.2g} particle-steps/s, "
            f"about {_duration(left) if left == left else '?'} left"
        )
