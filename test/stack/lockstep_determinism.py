#!/usr/bin/python3
"""Full-stack determinism in lockstep: roslaunch sim.launch runs one scenario
three times, twice undisturbed and once while the nodelet manager (bridge,
fusion, VPF) is repeatedly frozen with SIGSTOP for 0.3 s, as a loaded host
would deschedule it. All three results JSON files must be identical except for
latency_ms and wall_time_s: the simulator waits for the stack, and the bridge's
watchdogs run on the simulator's clock (watchdogs_on_peer_clock), so neither
the host's speed nor its stalls may change a run. With --hfr-run, the same
scenario in process (pipeline::Pipeline, no ROS or LCM) must give that result
too: the two differ only in transport (DESIGN section 2).

  lockstep_determinism.py --scenario FILE --results JUNIT.xml [--hfr-run EXE --config DIR] [--keep DIR]

Run inside scripts/netns (LCM); it starts its own ROS master on a spare port.
"""
import argparse
import json
import os
import pathlib
import signal
import socket
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

RUN_TIMEOUT_S = 120.0
STALL_S = 0.3       # each freeze of the nodelet manager
RESUME_S = 0.1      # between freezes
IGNORED = {"latency_ms", "wall_time_s"}  # host-dependent by nature
NOT_COMPARED_IN_PROCESS = IGNORED | {"mode"}


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def size_or0(path):
    try:
        return os.path.getsize(path)
    except OSError:
        return 0


def manager_pid(launch):
    """PID of the nodelet manager that roslaunch started (one of its children)."""
    out = subprocess.run(["ps", "-eo", "pid,ppid,args"], capture_output=True, text=True).stdout
    for line in out.splitlines()[1:]:
        pid, ppid, args = line.split(None, 2)
        if int(ppid) == launch.pid and "__name:=hfr_manager" in args:
            return int(pid)
    return None


def run(scenario, results, log, stall):
    """One roslaunch of sim.launch; with stall, freezes the manager until the
    results file appears. Returns (results dict or None, freezes, error)."""
    env = dict(os.environ, ROS_MASTER_URI=f"http://localhost:{free_port()}")
    if os.path.exists(results):
        os.remove(results)  # its appearance ends the freezing
    with open(log, "w") as out:
        launch = subprocess.Popen(
            ["roslaunch", "human_friendly_robot", "sim.launch", f"scenario:={scenario}", f"results:={results}"],
            stdout=out, stderr=subprocess.STDOUT, env=env)
        freezes = 0
        deadline = time.monotonic() + RUN_TIMEOUT_S
        try:
            pid = None
            while stall and launch.poll() is None and time.monotonic() < deadline and not size_or0(results):
                pid = pid or manager_pid(launch)
                if pid is None:
                    time.sleep(0.01)
                    continue
                os.kill(pid, signal.SIGSTOP)
                time.sleep(STALL_S)
                os.kill(pid, signal.SIGCONT)
                freezes += 1
                time.sleep(RESUME_S)
            launch.wait(timeout=max(1.0, deadline - time.monotonic()))
        except (subprocess.TimeoutExpired, ProcessLookupError) as e:
            launch.send_signal(signal.SIGINT)
            try:
                launch.wait(timeout=15)
            except subprocess.TimeoutExpired:
                launch.kill()
            if isinstance(e, subprocess.TimeoutExpired):
                return None, freezes, f"roslaunch did not finish within {RUN_TIMEOUT_S:.0f} s"
    try:
        return json.loads(pathlib.Path(results).read_text()), freezes, ""
    except (OSError, ValueError) as e:
        return None, freezes, f"no readable results file {results}: {e} (log: {log})"


def differences(a, b):
    keys = (set(a) | set(b)) - IGNORED
    return [f"{k}: {a.get(k)!r} != {b.get(k)!r}" for k in sorted(keys) if a.get(k) != b.get(k)]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--results", required=True, help="JUnit XML to write")
    ap.add_argument("--keep", help="folder for the results JSON and logs (default: a temp folder)")
    ap.add_argument("--hfr-run", help="the scenario runner, to compare with the in-process run")
    ap.add_argument("--config", help="config folder of the in-process run (the stack's config files)")
    args = ap.parse_args()
    # Nodes run in ROS_HOME: every path they get must be absolute.
    args.scenario = os.path.abspath(args.scenario)
    work = pathlib.Path(args.keep or tempfile.mkdtemp(prefix="hfr_determinism_")).resolve()
    work.mkdir(parents=True, exist_ok=True)
    name = pathlib.Path(args.scenario).stem

    cases = []  # (name, seconds, failure message or "")
    runs = {}
    for label, stall in (("first", False), ("second", False), ("stalled", True)):
        t0 = time.monotonic()
        res, freezes, error = run(args.scenario, str(work / f"{label}.json"), str(work / f"{label}.log"), stall)
        runs[label] = res
        if stall and not error and freezes < 3:
            error = f"only {freezes} freezes landed during the run: the stall was not exercised"
        print(f"{label}: {'ok' if res else error}" + (f", {freezes} freezes of {STALL_S} s" if stall else ""))
        cases.append((f"{label}_run_completes", time.monotonic() - t0, error))

    def compare(case, x, y):
        if runs[x] is None or runs[y] is None:
            cases.append((case, 0.0, f"missing results ({x} or {y} run failed)"))
            return
        d = differences(runs[x], runs[y])
        cases.append((case, 0.0, "; ".join(d)))
        print(f"{case}: {'identical' if not d else 'DIFFERENT: ' + '; '.join(d)}")

    compare("repeated_run_is_identical", "first", "second")
    compare("stalled_run_is_identical", "first", "stalled")
    if args.hfr_run:
        out = work / "inprocess.json"
        cmd = [args.hfr_run, "--scenario", args.scenario, "--results", str(out), "--quiet"]
        if args.config:
            cmd += ["--config", args.config]
        subprocess.run(cmd, capture_output=True, text=True)
        try:
            inproc = json.loads(out.read_text())[0]
            stack = runs["first"]
            d = [] if stack is None else [
                f"{k}: {inproc.get(k)!r} (in process) != {stack.get(k)!r} (stack)"
                for k in sorted(set(stack) - NOT_COMPARED_IN_PROCESS) if inproc.get(k) != stack.get(k)]
            error = "missing results (first run failed)" if stack is None else "; ".join(d)
        except (OSError, ValueError, IndexError) as e:
            error = f"no in-process results from {' '.join(cmd)}: {e}"
        cases.append(("inprocess_run_is_identical", 0.0, error))
        print(f"inprocess_run_is_identical: {'identical' if not error else 'DIFFERENT: ' + error}")

    suite = ET.Element("testsuite", name=f"lockstep_determinism_{name}", tests=str(len(cases)),
                       failures=str(sum(1 for c in cases if c[2])), errors="0")
    for case, seconds, failure in cases:
        tc = ET.SubElement(suite, "testcase", classname=f"lockstep_determinism.{name}", name=case,
                           time=f"{seconds:.3f}")
        if failure:
            ET.SubElement(tc, "failure", message=failure).text = failure
    pathlib.Path(args.results).parent.mkdir(parents=True, exist_ok=True)
    ET.ElementTree(suite).write(args.results, encoding="utf-8", xml_declaration=True)
    failed = [c for c in cases if c[2]]
    print(f"{len(cases) - len(failed)} passed, {len(failed)} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
