"""Progress of a running LIGGGHTS cooling run, for the rule's log: read from its thermo output."""

import re
import time

__all__ = ["Progress", "PROGRESS_INTERVAL"]

#: Seconds between two progress lines in the log (and one at the end).
PROGRESS_INTERVAL = 30.0
_THERMO = re.compile(r"^\s*(\d+)\s+(\d+)\s+([-+0-9.eE]+)\s*$")  # in.hcs: thermo_style custom step atoms ke


def _duration(seconds):
    minutes, s = divmod(int(round(seconds)), 60)
    hours, m = divmod(minutes, 60)
    return f"{hours} h {m} min" if hours else (f"{m} min {s} s" if m else f"{s} s")


class Progress:
    """Called with each stdout line of LIGGGHTS; writes a line such as

    ``progress: 45.0 % (step 1100000 of 2444000), t = 27.0 tau_c(0), T/T0 = 0.301, 4.6e+07 particle-steps/s,
    about 1 min 3 s left``

    to ``log`` at most every ``interval`` seconds and at the last step.  T/T0 = 2 KE / (N d T0), from the
    thermo column ke (the total translational kinetic energy, LIGGGHTS si units, not normalised).
    """

    def __init__(self, setup, log, interval=PROGRESS_INTERVAL, clock=time.monotonic):
        self.setup, self.log, self.interval, self.clock = setup, log, interval, clock
        self.start = self.last = None

    def __call__(self, line):
        match = _THERMO.match(line)
        if not match:
            return
        step, atoms, ke = int(match.group(1)), int(match.group(2)), float(match.group(3))
        now = self.clock()
        if self.start is None:
            self.start = self.last = (now, step)
            return
        if now - self.last[0] < self.interval and step < self.setup.steps:
            return
        self.last = (now, step)
        s = self.setup
        elapsed, done = now - self.start[0], step - self.start[1]
        rate = done * atoms / elapsed if elapsed > 0 else float("nan")
        left = (s.steps - step) * atoms / rate if rate > 0 else float("nan")
        T = 2 * ke / (atoms * s.dimension * s.T0)
        self.log.write(
            f"progress: {100 * step / s.steps:.1f} % (step {step} of {s.steps}), t = "
            f"{step * s.dt / s.tauc0:.1f} tau_c(0), T/T0 = {T:.4g}, {rate:.2g} particle-steps/s, "
            f"about {_duration(left) if left == left else '?'} left\n"
        )
        self.log.flush()
