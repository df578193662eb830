"""Checks of the DSME post-processing measures (tutorials/sloshing/dsmeTank2D/scripts/mpsPost.py)
on synthetic signals and files. Usage: python3 postProcessingTest.py SCRIPTS_DIR
Standard library only; exits non-zero on the first failed check."""

import math
import os
import random
import sys
import tempfile

sys.path.insert(0, sys.argv[1])
import mpsPost  # noqa: E402

T = mpsPost.PERIOD


def check(ok, what):
    if not ok:
        print("FAILED:", what)
        sys.exit(1)
    print("ok:", what)


def synthetic(noise_amp=0.0, noise_hz=60.0, dt=5e-4, periods=6):
    """A slow wet/dry swing plus one smooth 2 kPa impact per period (σ = 0.04 s
    after the period's start + 0.3 T), optional high-frequency ringing."""
    t, p = [], []
    n = int(math.ceil(periods * T / dt))
    for i in range(n + 1):
        ti = i * dt
        phase = (ti % T) - 0.3 * T
        base = 800 * max(0.0, math.sin(2 * math.pi * ti / T))
        impact = 2000 * math.exp(-0.5 * (phase / 0.04) ** 2)
        p.append(base + impact + noise_amp * math.sin(2 * math.pi * noise_hz * ti))
        t.append(ti)
    return t, p


def test_index():
    t, p = synthetic()
    clean = mpsPost.p3_measures(t, p)
    check(len(clean["peaks"]) == 6, "one impact peak per complete period")
    check(all(abs(pk - 2000 - 800 * math.sin(2 * math.pi * 0.3)) < 20 for pk in clean["peaks"]),
          "raw peak is the impact plus the swing")
    check(clean["index"] < 0.01, "smooth signal: index {:.4f} < 0.01".format(clean["index"]))
    t, p = synthetic(noise_amp=200.0)
    noisy = mpsPost.p3_measures(t, p)
    expected = 200 / math.sqrt(2) / (sum(clean["lpPeaks"]) / len(clean["lpPeaks"]))
    check(abs(noisy["index"] - expected) < 0.1 * expected,
          "60 Hz ringing of 200 Pa: index {:.4f} ~ {:.4f}".format(noisy["index"], expected))
    # Noise only inside the impact windows does not count.
    random.seed(1)
    t, p = synthetic()
    q = list(p)
    for i, ti in enumerate(t):
        if abs((ti % T) - 0.3 * T) < 0.05 * T:
            q[i] += random.uniform(-500, 500)
    inside = mpsPost.p3_measures(t, q)
    check(inside["index"] < 0.03, "noise within the impacts only: index {:.4f} < 0.03".format(inside["index"]))


def test_whole_period_index():
    # Over whole periods the smooth impact (σ = 0.04 s) passes a 50 f low-pass
    # untouched; 200 Pa of 60 Hz ringing is measured everywhere alike.
    t, p = synthetic()
    clean = mpsPost.p3_measures(t, p, fc_factor=50, impact_window=False)
    check(clean["index"] < 0.01, "smooth signal, whole periods, fc 50 f: index {:.4f} < 0.01".format(clean["index"]))
    t, p = synthetic(noise_amp=200.0, noise_hz=300.0)
    noisy = mpsPost.p3_measures(t, p, fc_factor=50, impact_window=False)
    expected = 200 / math.sqrt(2) / (sum(clean["lpPeaks"]) / len(clean["lpPeaks"]))
    check(abs(noisy["index"] - expected) < 0.1 * expected,
          "300 Hz ringing, whole periods: index {:.4f} ~ {:.4f}".format(noisy["index"], expected))


def test_low_pass_gain():
    fc = 5.0
    for f, lo, hi in ((0.5, 0.98, 1.01), (fc, 0.65, 0.76), (40.0, 0.0, 0.02)):
        t = [i * 1e-3 for i in range(8000)]
        v = [math.sin(2 * math.pi * f * ti) for ti in t]
        _, _, lp = mpsPost.low_pass(t, v, fc)
        mid = lp[2000:6000]
        gain = math.sqrt(2 * sum(x * x for x in mid) / len(mid))
        check(lo <= gain <= hi, "low-pass gain at {} Hz is {:.3f}".format(f, gain))


def test_files():
    with tempfile.TemporaryDirectory() as case:
        # A restarted probe file in a second start folder: later rows win.
        for t0, rows in (("0", [(0, 1), (0.1, 2), (0.2, 3)]), ("0.1", [(0.1, 5), (0.3, 6)])):
            d = os.path.join(case, "postProcessing", "probes", t0)
            os.makedirs(d)
            with open(os.path.join(d, "p"), "w") as f:
                f.write("# Probe 0 (0 0.35 0)\n#    Probe     0\n#     Time\n")
                for r in rows:
                    f.write("{:>14} {:>14}\n".format(*r))
        times, cols = mpsPost.read_probes(case)
        check(times == [0, 0.1, 0.3] and cols[0] == [1, 5, 6], "probe files of a restart are joined")
        with open(os.path.join(case, "log.mpsSloshingFoam"), "w") as f:
            f.write("Time = 0.001\n\nPCG:  Solving for p, Initial residual = 1, Final residual = 1e-9, "
                    "No Iterations 40\nExecutionTime = 0.5 s  ClockTime = 1 s\n\nTime = 0.002\n\n"
                    "PCG:  Solving for p, Initial residual = 1, Final residual = 1e-9, No Iterations 60\n"
                    "\n--> FOAM FATAL ERROR:\nSafety limit: fluid particle 3 at time 0.002 s: it left the tank\n")
        log = mpsPost.read_log(case)
        check(log["status"] == "stopped" and log["steps"] == 2 and log["meanIter"] == 50 and log["wall"] == 1,
              "log of a stopped run: {}".format(log))
        with open(os.path.join(case, "log.mpsSloshingFoam"), "a") as f:
            f.write("Steps 2, mean PPE iterations 50\n\nEnd\n")
        log = mpsPost.read_log(case)
        check(log["steps"] == 2 and log["meanIter"] == 50, "the final Steps line is read")


if __name__ == "__main__":
    test_index()
    test_whole_period_index()
    test_low_pass_gain()
    test_files()
    print("all post-processing checks passed")
