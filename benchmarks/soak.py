#!/usr/bin/env python3
"""Soak and faults of the bridge (issue 60), a macro benchmark, not CI.

    /usr/bin/python3 benchmarks/soak.py [--minutes 30] [--kills 20]
        [--bin build/apps/tac2motion] [--policy models/v3/tac2motion_cylinder.pt]
        [--out runs/soak]

1. Soak: hwsim and deploy (the policy at its own rate) for --minutes; the
   resident memory of both sampled every 10 s (rss.csv); growth is measured
   from the end of a one-minute warm-up. The two summaries give the loops'
   deadline misses.
2. Faults: --kills random kill -9 of either side at a random moment while
   deploy drives the hand. A killed deploy: how long until the hand holds
   (hwsim's own log line, its clock), then a new deploy must drive the hand
   again. A killed hwsim: a new one starts and the running deploy must drive
   it again (no DDS stall).
Prints one summary line per phase and writes soak.json in --out.
"""

import argparse
import datetime
import json
import os
import random
import re
import signal
import subprocess
import sys
import time

LOG_TIME = re.compile(r"^\[(\d{4}-\d\d-\d\d \d\d:\d\d:\d\d\.\d{3})\]")


def rss_kb(pid):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
    except OSError:
        pass
    return 0


def log_events(path, text):
    """Wall-clock times (s since the epoch) of log lines containing text."""
    times = []
    try:
        with open(path, errors="replace") as f:
            for line in f:
                if text in line:
                    m = LOG_TIME.match(line)
                    if m:
                        stamp = datetime.datetime.strptime(m.group(1), "%Y-%m-%d %H:%M:%S.%f")
                        times.append(stamp.timestamp())
    except OSError:
        pass
    return times


class Node:
    def __init__(self, args, log):
        self.log = log
        self.proc = subprocess.Popen(args, stdout=open(log, "w"), stderr=subprocess.STDOUT)

    def alive(self):
        return self.proc.poll() is None

    def kill(self):
        if self.alive():
            self.proc.send_signal(signal.SIGKILL)
        self.proc.wait()

    def stop(self, timeout=30):
        if self.alive():
            self.proc.send_signal(signal.SIGINT)
            try:
                self.proc.wait(timeout)
            except subprocess.TimeoutExpired:
                self.kill()


def wait_for(path, text, after, timeout):
    """Seconds from `after` to the first matching log line past it, or None."""
    end = time.time() + timeout
    while time.time() < end:
        later = [t for t in log_events(path, text) if t >= after - 0.002]
        if later:
            return later[0] - after
        time.sleep(0.05)
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", default="build/apps/tac2motion")
    ap.add_argument("--policy", default="models/v3/tac2motion_cylinder.pt")
    ap.add_argument("--minutes", type=float, default=30)
    ap.add_argument("--kills", type=int, default=20)
    ap.add_argument("--domain", type=int, default=91)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default="runs/soak")
    a = ap.parse_args()
    if not os.path.isfile(a.bin) or not os.path.isfile(a.policy):
        sys.exit(f"soak: need {a.bin} and {a.policy}")
    if a.minutes < 2 or a.kills < 0:
        sys.exit("soak: --minutes >= 2 (one is the warm-up), --kills >= 0")
    os.makedirs(a.out, exist_ok=True)
    rng = random.Random(a.seed)
    dom = ["--domain", str(a.domain)]
    hwsim_args = [a.bin, "hwsim", "--policy", a.policy, *dom]
    deploy_args = [a.bin, "deploy", "--policy", a.policy, "--state-timeout", "30", *dom]
    result = {"cpu": subprocess.run(["sh", "-c", "lscpu | sed -n 's/^Model name: *//p'"],
                                    capture_output=True, text=True).stdout.strip(),
              "minutes": a.minutes, "kills": a.kills}

    # 1. Soak.
    seconds = a.minutes * 60
    hand = Node(hwsim_args + ["--duration", str(seconds + 90)], f"{a.out}/hwsim_soak.log")
    time.sleep(5)
    deploy = Node(deploy_args + ["--duration", str(seconds)], f"{a.out}/deploy_soak.log")
    begin = time.time()
    samples = []
    with open(f"{a.out}/rss.csv", "w") as f:
        f.write("t_s,hwsim_kb,deploy_kb\n")
        while deploy.alive():
            t = time.time() - begin
            row = (round(t, 1), rss_kb(hand.proc.pid), rss_kb(deploy.proc.pid))
            if row[2] > 0:
                samples.append(row)
                f.write("%s,%d,%d\n" % row)
                f.flush()
            time.sleep(10)
    deploy.proc.wait()
    hand.stop()
    warm = [s for s in samples if s[0] >= 60]
    growth = {}
    for i, name in ((1, "hwsim"), (2, "deploy")):
        if len(warm) >= 2 and warm[0][i] > 0:
            growth[name] = (warm[-1][i] - warm[0][i]) / warm[0][i]
    misses = {}
    for name, node in (("hwsim", hand), ("deploy", deploy)):
        text = open(node.log, errors="replace").read()
        m = re.findall(r"(\d+) deadline misses", text)
        misses[name] = int(m[-1]) if m else None
    result["soak"] = {"samples": len(samples), "rss_growth_after_warmup": growth,
                      "deadline_misses": misses, "deploy_rc": deploy.proc.returncode,
                      "rss_first_kb": samples[0][1:] if samples else None,
                      "rss_last_kb": samples[-1][1:] if samples else None}
    print("soak: %.0f min, RSS growth after warm-up hwsim %s deploy %s, deadline misses %s"
          % (a.minutes, "%.2f%%" % (100 * growth["hwsim"]) if "hwsim" in growth else "?",
             "%.2f%%" % (100 * growth["deploy"]) if "deploy" in growth else "?", misses))

    # 2. Faults.
    hand = Node(hwsim_args, f"{a.out}/hwsim_kill_0.log")
    time.sleep(5)
    deploy = Node(deploy_args + ["--duration", "0"], f"{a.out}/deploy_kill_0.log")
    holds, resumes, failures = [], [], []
    for k in range(1, a.kills + 1):
        if wait_for(hand.log, "-> running", time.time() - 3600, 60) is None:
            failures.append(f"kill {k}: the hand never ran before the kill")
        time.sleep(rng.uniform(1.0, 5.0))
        victim = rng.choice(["deploy", "hwsim"])
        t_kill = time.time()
        if victim == "deploy":
            deploy.kill()
            hold = wait_for(hand.log, "running -> holding", t_kill, 5)
            if hold is None:
                failures.append(f"kill {k} (deploy): the hand did not hold within 5 s")
            else:
                holds.append(hold)
            deploy = Node(deploy_args + ["--duration", "0"], f"{a.out}/deploy_kill_{k}.log")
        else:
            hand.kill()
            hand = Node(hwsim_args, f"{a.out}/hwsim_kill_{k}.log")
        t_restart = time.time()
        resumed = wait_for(hand.log, "-> running", t_restart, 60)
        if resumed is None or not deploy.alive():
            failures.append(f"kill {k} ({victim}): the hand was not driven again within 60 s"
                            + ("" if deploy.alive() else " (deploy exited)"))
        else:
            resumes.append((victim, resumed))
    deploy.stop()
    hand.stop()
    holds.sort()
    result["faults"] = {
        "kills": a.kills, "deploy_kills": len(holds) + sum("(deploy)" in f for f in failures),
        "hold_s": holds, "hold_max_s": max(holds) if holds else None,
        "holds_within_250ms": sum(h <= 0.25 for h in holds),
        "resumed": len(resumes), "resume_s_max": max((r for _, r in resumes), default=None),
        "failures": failures}
    print("faults: %d kills, deploy killed %d: hold max %s s (%d within 250 ms); resumed %d/%d; "
          "failures %d" % (a.kills, result["faults"]["deploy_kills"],
                           "%.3f" % max(holds) if holds else "-",
                           result["faults"]["holds_within_250ms"], len(resumes), a.kills,
                           len(failures)))
    for f in failures:
        print("  " + f)
    tmp = f"{a.out}/soak.json.tmp"
    with open(tmp, "w") as f:
        json.dump(result, f, indent=1)
    os.replace(tmp, f"{a.out}/soak.json")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
