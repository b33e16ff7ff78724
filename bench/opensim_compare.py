#!/usr/bin/env python3
"""myospace against OpenSim 4.6 on the shared models: CPU per simulated second at equal accuracy.

For each model: OpenSim's forward run as in validation/reference/generate_osim_forward.py
(every muscle excited at 0.5 by a PrescribedController, from OpenSim's default state with
equilibrated muscles, Runge-Kutta-Merson) at accuracy 1e-5 and at OpenSim's default (1e-3),
and ours (`myospace run`, CVODE) at rtol = atol from 1e-3 down to 1e-8; the accuracy of every
run is its largest coordinate error against OpenSim's accuracy-1e-8 run
(validation/reference/opensim46_forward_<model>.csv, 100 Hz rows). Ours is matched to each
OpenSim run by the loosest of our tolerances that is at least as accurate. Repetitions are
interleaved (OpenSim, ours, OpenSim, ours, ...) and the best of each is kept, since the
machine is shared. Prints per model: both CPU s per simulated s, the ratio, the accuracies,
our steps / RHS / Jacobians / rejections, and our time profile.

OpenSim comes from pip (opensim==4.6) in a virtual environment this script creates on first
use (bench/.venv-opensim, or $MYOSPACE_OSIM_VENV); the product never needs it.

Usage (repository root, ../shared present, myospace built):
    python3 bench/opensim_compare.py [MODEL ...] [--repeats N]
MODEL: gait10dof18musc leg6dof9musc gait2354 gait2392_thelen gait2392_millard arm26 rajagopal2016
(default: all; Rajagopal2016 for 0.5 s, the length of its reference, the others 1 s);
--repeats N: interleaved repetitions of each matched pair (default 3)
"""
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED = os.path.join(os.path.dirname(ROOT), "shared", "models", "opensim")
MODELS = {
    "gait10dof18musc": "Gait10dof18musc/gait10dof18musc.osim",
    "leg6dof9musc": "Leg6Dof9Musc/leg6dof9musc.osim",
    "gait2354": "Gait2354_Simbody/gait2354_simbody.osim",
    "gait2392_thelen": "Gait2392_Simbody/gait2392_thelen2003muscle.osim",
    "gait2392_millard": "Gait2392_Simbody/gait2392_millard2012muscle.osim",
    "arm26": "Arm26/arm26.osim",
    "rajagopal2016": "Rajagopal2016/Rajagopal2016.osim",
}
# simulated seconds per model: the length of its OpenSim accuracy-1e-8 reference
# (validation/reference/generate_osim_forward.py END_TIMES)
END_TIMES = {"rajagopal2016": 0.5}
OURS_RTOLS = [1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6, 1e-6, 1e-7, 1e-8]
END_TIME = 1.0


def ensure_opensim():
    venv = os.environ.get("MYOSPACE_OSIM_VENV", os.path.join(ROOT, "bench", ".venv-opensim"))
    python = os.path.join(venv, "bin", "python")
    if not os.path.exists(python):
        subprocess.check_call([sys.executable, "-m", "venv", venv])
        subprocess.check_call([python, "-m", "pip", "install", "-q", "opensim==4.6", "numpy"])
    return python


# run inside the venv: one OpenSim forward run, printing CPU seconds, then the 100 Hz rows
OPENSIM_RUN = r'''
import sys, time, opensim as osim
path, accuracy, end = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
model = osim.Model(path)
controller = osim.PrescribedController()
muscles = model.getMuscles()
for i in range(muscles.getSize()):
    controller.addActuator(muscles.get(i))
    controller.prescribeControlForActuator(muscles.get(i).getName(), osim.Constant(0.5))
model.addController(controller)
state = model.initSystem()
model.equilibrateMuscles(state)
model.realizeDynamics(state)
initial = [(muscles.get(i).getName(), muscles.get(i).getActivation(state)) for i in range(muscles.getSize())]
coords = [model.getCoordinateSet().get(i) for i in range(model.getCoordinateSet().getSize())]
manager = osim.Manager(model)
manager.setIntegratorAccuracy(accuracy)
state.setTime(0.0)
manager.initialize(state)
rows = [[0.0] + [c.getValue(state) for c in coords]]
cpu = 0.0
for k in range(1, int(round(end * 100)) + 1):
    t0 = time.process_time()
    state = manager.integrate(k / 100.0)
    cpu += time.process_time() - t0
    rows.append([state.getTime()] + [c.getValue(state) for c in coords])
print("cpu", cpu)
print("activations", " ".join("%s=%.17g" % (name, a) for name, a in initial))
print("header", ",".join(["time"] + [c.getName() + ".q" for c in coords]))
for r in rows:
    print(",".join("%.12g" % v for v in r))
'''


def read_csv(path):
    lines = [l.strip() for l in open(path) if l.strip() and not l.startswith("#")]
    header = lines[0].split(",")
    return header, [[float(x) for x in l.split(",")] for l in lines[1:]]


def error_against(header, rows, ref_header, ref_rows):
    worst = 0.0
    for j, name in enumerate(ref_header):
        if not name.endswith(".q") or name not in header:
            continue
        k = header.index(name)
        times = [r[0] for r in rows]
        for ref in ref_rows:
            t = ref[0]
            if t > times[-1] + 1e-9:
                continue
            i = min(range(len(times)), key=lambda n: abs(times[n] - t))
            if abs(times[i] - t) > 1e-9:
                continue
            worst = max(worst, abs(rows[i][k] - ref[j]))
    return worst


def run_opensim(python, model, accuracy, end_time):
    out = subprocess.run([python, "-c", OPENSIM_RUN, model, str(accuracy), str(end_time)],
                         capture_output=True, text=True, check=True).stdout.splitlines()
    out = [l for l in out if not l.startswith("[")]  # OpenSim's log lines
    first = next(i for i, l in enumerate(out) if l.startswith("cpu "))
    cpu = float(out[first].split()[1])
    activations = dict(kv.split("=") for kv in out[first + 1].split()[1:])
    header = out[first + 2].split(" ", 1)[1].split(",")
    rows = [[float(x) for x in l.split(",")] for l in out[first + 3:] if l]
    return cpu, activations, header, rows


def run_ours(model, activations, rtol, scratch, end_time):
    scenario = os.path.join(scratch, "s.xml")
    initial = "".join('<activation muscle="%s" value="%s"/>' % (m, v) for m, v in activations.items())
    with open(scenario, "w") as f:
        f.write('<scenario name="bench" version="1"><model file="%s"/><time start="0" end="%g"/>'
                '<integrator relative_tolerance="%g" absolute_tolerance="%g" max_step="0.01"/>'
                '<output rate="100" muscles="false"/><initial_state>%s</initial_state>'
                '<excitations default="0.5"/></scenario>' % (model, end_time, rtol, rtol, initial))
    out = os.path.join(scratch, "o.csv")
    r = subprocess.run([os.path.join(ROOT, "build", "tools", "myospace"), "run", scenario, "-o", out],
                       capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit("myospace run failed: " + r.stderr[-500:])
    line = r.stderr.strip().splitlines()[-1]
    stats = dict(steps=int(re.search(r"steps (\d+)", line).group(1)),
                 rhs=int(re.search(r"right-hand sides (\d+)", line).group(1)),
                 jacobians=int(re.search(r"in (\d+) Jacobians", line).group(1)),
                 rejections=int(re.search(r"error-test failures (\d+)", line).group(1)),
                 wall=float(re.search(r"wall ([0-9.]+) s", line).group(1)),
                 profile=line.split("; time: ")[-1])
    header, rows = read_csv(out)
    return stats, header, rows


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    repeats = 3
    if "--repeats" in sys.argv:
        repeats = int(sys.argv[sys.argv.index("--repeats") + 1])
        args = [a for a in args if a != str(repeats)]
    names = args or list(MODELS)
    python = ensure_opensim()
    print("CPU s per simulated s (best of %d interleaved repetitions; this machine, shared); accuracy = max "
          "coordinate error (rad or m) against OpenSim at 1e-8, 100 Hz rows" % repeats)
    with tempfile.TemporaryDirectory(prefix="myospace_bench_") as scratch:
        for name in names:
            model = os.path.join(SHARED, MODELS[name])
            end_time = END_TIMES.get(name, END_TIME)
            ref_header, ref_rows = read_csv(os.path.join(ROOT, "validation", "reference",
                                                         "opensim46_forward_%s.csv" % name))
            osim = {}
            activations = None
            for accuracy in (1e-5, 1e-3):
                cpu, activations, header, rows = run_opensim(python, model, accuracy, end_time)
                osim[accuracy] = dict(cpu=cpu, error=error_against(header, rows, ref_header, ref_rows))
            ours = {}
            for rtol in OURS_RTOLS:
                stats, header, rows = run_ours(model, activations, rtol, scratch, end_time)
                ours[rtol] = dict(stats, error=error_against(header, rows, ref_header, ref_rows))
            for accuracy in (1e-5, 1e-3):
                target = osim[accuracy]["error"]
                matched = next((r for r in OURS_RTOLS if ours[r]["error"] <= target), None)
                if matched is None:
                    # the two differ by more than integration error at every tolerance (the
                    # unmodified Rajagopal2016: walker knees and double wraps, where OpenSim
                    # is not exact, docs/validation.md): no matched accuracy exists
                    print("%-17s OpenSim acc %-5g %.3f s/s (error %.2g) | myospace: no tolerance reaches that error "
                          "(%.2g at rtol 1e-8): no ratio at equal accuracy"
                          % (name, accuracy, osim[accuracy]["cpu"] / end_time, target, ours[OURS_RTOLS[-1]]["error"]))
                    continue
                best_osim, best_ours = osim[accuracy]["cpu"], ours[matched]["wall"]
                for _ in range(repeats - 1):  # interleaved repetitions
                    best_osim = min(best_osim, run_opensim(python, model, accuracy, end_time)[0])
                    best_ours = min(best_ours, run_ours(model, activations, matched, scratch, end_time)[0]["wall"])
                o = ours[matched]
                print("%-17s OpenSim acc %-5g %.3f s/s (error %.2g) | myospace rtol %-5g %.4f s/s (error %.2g) | "
                      "ratio %.1fx | steps %d, rhs %d, Jacobians %d, rejections %d | %s"
                      % (name, accuracy, best_osim / end_time, target, matched, best_ours / end_time, o["error"],
                         best_osim / best_ours if best_ours > 0 else float("inf"), o["steps"], o["rhs"],
                         o["jacobians"], o["rejections"], o["profile"]))
                sys.stdout.flush()


if __name__ == "__main__":
    main()
