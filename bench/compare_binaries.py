#!/usr/bin/python3
"""Side by side, in one run: every figure of the README's results table for two aniso binaries
(an earlier build and this one), so that a change to the engine is judged on ratios measured
under the same load. Uses ../shared/tools (the reference protocol's gen.py and checker) when it
is beside the clone, else bench/lib.sh's fallback: tests/support/cases.sh and `aniso stats`.

Usage: bench/compare_binaries.py OLD NEW [--quick] [--only SECTION,...]
Prints a Markdown report (tables old | new) on stdout; progress on stderr.
Sections: protocol2d protocol3d speed2d speed3d function hde solve.
"""
import json, math, os, statistics, subprocess, sys, tempfile, time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
TOOLS = os.path.join(ROOT, "..", "shared", "tools")
PY = "/usr/bin/python3"
F2 = "tanh(60*x)-tanh(60*(x-y)-30)"
CIRCLE = "tanh(50*(sqrt((x-0.5)^2+(y-0.5)^2)-0.25))"


def log(msg):
    print(msg, file=sys.stderr, flush=True)


def run(cmd, **kw):
    t = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True, **kw)
    return p, time.monotonic() - t


HAVE_TOOLS = os.path.isdir(TOOLS)
CHECKER = "meshcheck.py" if HAVE_TOOLS else "aniso stats"
ANISO_FOR_CASES = os.path.join(ROOT, "build", "bin", "aniso")  # writes the cases without ../shared


def lib(fn, *args):
    """bench/lib.sh's bench_gen / bench_resample / bench_check (with or without ../shared)."""
    script = 'root="$1"; ANISO="$2"; shift 2; source "$root/bench/lib.sh" 2>/dev/null; "$@"'
    return run(["bash", "-c", script, "lib", ROOT, ANISO_FOR_CASES, fn, *args])[0]


def gen(case, n, stem):
    lib("bench_gen", case, str(n), stem)


def resample(case, mesh, sol):
    lib("bench_resample", case, mesh, sol)


def check(case, mesh):
    return json.loads(lib("bench_check", case, mesh).stdout)


def protocol(binary, case, n, cycles, w, tag):
    """The reference protocol (gradation off): start, CYCLES x (adapt; re-sample), checker JSON."""
    stem = os.path.join(w, tag)
    gen(case, n, stem)
    wall = 0.0
    for _ in range(cycles):
        p, t = run([binary, "adapt", stem + ".mesh", "--metric", stem + ".sol", "-o", stem + "_n.mesh", "--hgrad", "-1", "-v", "-1"])
        if p.returncode > 1:
            raise SystemExit("%s %s: %s" % (binary, case, p.stderr))
        wall += t
        os.replace(stem + "_n.mesh", stem + ".mesh")
        resample(case, stem + ".mesh", stem + ".sol")
    r = check(case, stem + ".mesh")
    r["seconds_per_cycle"] = wall / cycles
    return r


def table(title, header, rows):
    out = ["", "### " + title, "", "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return out


def section_protocol(bins, w, cases):
    rows = []
    for case, n in cases:
        for name, b in bins:
            log("protocol %s %s" % (case, name))
            r = protocol(b, case, n, 5, w, "%s_%s" % (case, name))
            rows.append([case, name, r["elements"], "%.2f" % r["elements_over_target"], "%.2f%%" % (100 * r["len_in_range"]),
                         "%.3f" % r["q_min"], "%.3f" % r["q_mean"], "%.3f" % r["seconds_per_cycle"]])
    return rows


def one_pass(bins, w, case, n, extra, repeats):
    """One adaptation of a case's start by both binaries at the same time, each pinned to one of
    the two cores (swapped every repeat, since the cores are not equally fast here), timed by
    their CPU time: the pair sees the same load, so the ratio of a pair is what this machine can
    measure (sequential wall times drifted by 20% between the runs of one binary). Reports the
    median CPU time and the median of the per-pair ratios new/old."""
    stem = os.path.join(w, "%s_%d" % (case, n))
    gen(case, n, stem)
    cpu = {name: [] for name, _ in bins}
    ratios = []
    res = {}
    for k in range(repeats):
        procs = {}
        for core, (name, b) in enumerate(bins if k % 2 == 0 else bins[::-1]):
            out = "%s_%s.mesh" % (stem, name)
            cmd = ["taskset", "-c", str(core), b, "adapt", stem + ".mesh", "--metric", stem + ".sol", "-o", out,
                   "--hgrad", "-1", "-v", "-1"] + extra
            procs[subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE).pid] = (name, out)
        pair = {}
        while procs:
            pid, status, usage = os.wait4(-1, 0)
            if pid not in procs:
                continue
            name, out = procs.pop(pid)
            if os.waitstatus_to_exitcode(status) > 1:
                raise SystemExit("%s failed on %s" % (name, case))
            pair[name] = usage.ru_utime + usage.ru_stime
            res[name] = out
        for name, _ in bins:
            cpu[name].append(pair[name])
        ratios.append(pair[bins[1][0]] / pair[bins[0][0]])
    rows = []
    for name, _ in bins:
        r = check(case, res[name])
        t = statistics.median(cpu[name])
        rows.append([case + (" " + " ".join(extra) if extra else ""), name, r["elements"], "%.2f%%" % (100 * r["len_in_range"]),
                     "%.3f" % r["q_min"], "%.3f" % t, "%.0f" % (r["elements"] / t),
                     "%.3f" % statistics.median(ratios) if name == bins[1][0] else ""])
    return rows


def error_of(binary, mesh, fn):
    p, _ = run([binary, "error", mesh, "--function", fn, "--json", "-v", "-1"])
    return json.loads(p.stdout)


def section_function(bins, w, hde):
    rows = []
    start = os.path.join(w, "s20.mesh")
    run([bins[0][1], "generate", "square", "20", "-o", start])
    for fname, fn in (("f2", F2), ("circle", CIRCLE)):
        for n in (4000, 16000):
            for name, b in bins:
                log("%s %s %d %s" % ("hde" if hde else "function", fname, n, name))
                out = os.path.join(w, "%s_%d_%s_%s.mesh" % (fname, n, name, "h" if hde else "m"))
                cmd = [b, "hde" if hde else "adapt", start, "--function", fn, "--target", str(n), "-o", out, "-v", "-1"]
                p, t = run(cmd)
                e = error_of(b, out, fn)
                rows.append([fname, n, name, e["elements"], "%.3e" % e["l2"], "%.3e" % e["max"], "%.3g" % e["sigma_max"], "%.2f" % t])
    return rows


def u_sol(outdir):
    """u of a solve: u.sol (solution.sol before it was renamed, for older binaries)."""
    p = os.path.join(outdir, "u.sol")
    return p if os.path.exists(p) else os.path.join(outdir, "solution.sol")


def solve_at_count(binary, problem, method, w, tag, target=4400):
    """aniso solve, the target corrected (at most 3 more runs) until the count is 4400 ± 5%."""
    asked, best = target, None
    for k in range(4):
        outdir = os.path.join(w, "%s_%d" % (tag, k))
        extra = ["--method", method] + ([] if asked == target else ["--target", str(asked)])
        p, t = run([binary, "solve", problem, "-o", outdir, "--json", "-v", "-1"] + extra)
        rep = json.loads(p.stdout) if p.returncode in (0, 1) and p.stdout.strip() else None
        if rep is None:
            return {"rc": p.returncode, "msg": p.stderr.strip()[:200]}
        n = rep["elements"]
        cand = {"dir": outdir, "elements": n, "wall": t, "asked": asked, "rc": p.returncode}
        if best is None or abs(math.log(n / target)) < abs(math.log(best["elements"] / target)):
            best = cand
        if abs(n / target - 1) <= 0.05:
            break
        asked = max(100, round(asked * target / n))
    return best


def section_solve(bins, w):
    ex = os.path.join(ROOT, "examples")
    # the convection–diffusion reference: P1 on the 500x500 grid graded towards (0, 1), as bench/solve_2d.sh
    n = 500
    xs = [(i / n) ** 2 for i in range(n + 1)]
    ys = [1 - ((n - j) / n) ** 2 for j in range(n + 1)]
    vid = lambda i, j: j * (n + 1) + i + 1
    g = os.path.join(w, "graded.mesh")
    with open(g, "w") as f:
        f.write("MeshVersionFormatted 2\nDimension 2\nVertices\n%d\n" % ((n + 1) ** 2))
        for j in range(n + 1):
            f.write("".join("%.17g %.17g 0\n" % (xs[i], ys[j]) for i in range(n + 1)))
        f.write("Triangles\n%d\n" % (2 * n * n))
        for j in range(n):
            f.write("".join("%d %d %d 0\n%d %d %d 0\n" % (vid(i, j), vid(i + 1, j), vid(i + 1, j + 1), vid(i, j), vid(i + 1, j + 1), vid(i, j + 1)) for i in range(n)))
        f.write("Edges\n%d\n" % (4 * n))
        f.write("".join("%d %d 1\n" % (vid(i, 0), vid(i + 1, 0)) for i in range(n)))
        f.write("".join("%d %d 2\n" % (vid(n, j), vid(n, j + 1)) for j in range(n)))
        f.write("".join("%d %d 3\n" % (vid(i + 1, n), vid(i, n)) for i in range(n)))
        f.write("".join("%d %d 4\n" % (vid(0, j + 1), vid(0, j)) for j in range(n)))
        f.write("Corners\n4\n%d\n%d\n%d\n%d\nEnd\n" % (vid(0, 0), vid(n, 0), vid(n, n), vid(0, n)))
    pf = json.load(open(os.path.join(ex, "convection_diffusion.json")))
    pf["mesh"] = g
    refp = os.path.join(w, "ref.json")
    json.dump(pf, open(refp, "w"))
    log("solve: reference")
    run([bins[-1][1], "solve", refp, "-o", os.path.join(w, "ref"), "--cycles", "0", "-v", "-1"])
    against = {"convection_diffusion": ["--reference", os.path.join(w, "ref", "solution.mesh"), u_sol(os.path.join(w, "ref"))],
               "boundary_layers": ["--exact", json.load(open(os.path.join(ex, "boundary_layers.json")))["exact"]]}
    rows = []
    for prob in ("convection_diffusion", "boundary_layers"):
        for method in ("metric", "hde"):
            for name, b in bins:
                log("solve %s %s %s" % (prob, method, name))
                r = solve_at_count(b, os.path.join(ex, prob + ".json"), method, w, "%s_%s_%s" % (prob, method, name))
                if "dir" not in r:
                    rows.append([prob, method, name, "failed: %s" % r.get("msg", ""), "", "", ""])
                    continue
                p, _ = run([b, "compare", os.path.join(r["dir"], "solution.mesh"), u_sol(r["dir"])] + against[prob] + ["--json", "-v", "-1"])
                c = json.loads(p.stdout)
                rows.append([prob, method, name, c["elements"], "%.3e" % c["e_tot"], "%.3g" % c["sigma_max"],
                             "%.2f%s" % (r["wall"], "" if r["asked"] == 4400 else " (--target %d)" % r["asked"])])
    return rows


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    quick = "--quick" in sys.argv
    only = None
    if "--only" in sys.argv:
        only = set(sys.argv[sys.argv.index("--only") + 1].split(","))
        args = [a for a in args if a != sys.argv[sys.argv.index("--only") + 1]]
    old, new = (os.path.abspath(a) for a in args[:2])
    bins = [("old", old), ("new", new)]
    global ANISO_FOR_CASES
    ANISO_FOR_CASES = new
    if not HAVE_TOOLS:
        log("../shared/tools not found: cases from tests/support/cases.sh, figures by aniso stats")
    want = lambda s: only is None or s in only
    out = ["Written by `bench/compare_binaries.py` on %s: %d cores (%s), load average at start %s." % (
        time.strftime("%Y-%m-%d"), os.cpu_count(), open("/proc/cpuinfo").read().split("model name")[1].split(":")[1].split("\n")[0].strip(),
        open("/proc/loadavg").read().split()[0]),
        "old = `%s`, new = `%s`." % (old, new)]
    with tempfile.TemporaryDirectory() as w:
        if want("protocol2d"):
            out += table("Reference protocol 2D: 20x20, 5 cycles, gradation off (%s)" % CHECKER,
                         ["case", "binary", "elements", "n/target", "in band", "q_min", "q_mean", "s/cycle"],
                         section_protocol(bins, w, [("linear-2d", 20), ("rotated-2d", 20)]))
        if want("protocol3d"):
            out += table("Reference protocol 3D: 10x10x10 Kuhn, 5 cycles, gradation off (%s)" % CHECKER,
                         ["case", "binary", "elements", "n/target", "in band", "q_min", "q_mean", "s/cycle"],
                         section_protocol(bins, w, [("linear-3d-ugawg", 10), ("polar1-3d", 10)]))
        reps = 2 if quick else 6  # even: each binary as often on either core
        if want("speed2d"):
            rows = one_pass(bins, w, "linear-2d-x10", 60, [], reps) + one_pass(bins, w, "linear-2d-x10", 60, ["--interp", "size"], reps)
            out += table("One pass 2D: linear-2d-x10 from 60x60, gradation off; the two binaries at once, %d pairs" % reps,
                         ["case", "binary", "elements", "in band", "q_min", "CPU s", "elements/s", "new/old CPU"], rows)
        if want("speed3d"):
            rows = one_pass(bins, w, "linear-3d-ugawg", 10, [], reps) + one_pass(bins, w, "polar1-3d", 10, [], reps)
            rows += one_pass(bins, w, "linear-3d-x2", 20, [], 2 if quick else 4)
            out += table("One pass 3D: first cycle from the Kuhn start, gradation off; the two binaries at once",
                         ["case", "binary", "elements", "in band", "q_min", "CPU s", "elements/s", "new/old CPU"], rows)
        if want("function"):
            out += table("Adapting to a function: `aniso adapt --function F --target N` from 20x20 (L2 and max by aniso error)",
                         ["f", "N", "binary", "elements", "L2", "max", "σmax", "s"], section_function(bins, w, False))
        if want("hde"):
            out += table("HDE: `aniso hde --function F --target N` from 20x20",
                         ["f", "N", "binary", "elements", "L2", "max", "σmax", "s"], section_function(bins, w, True))
        if want("solve"):
            out += table("Solve → adapt: 8 cycles to 4400 ± 5% (e_tot by aniso compare)",
                         ["problem", "method", "binary", "elements", "e_tot", "σmax", "wall s"], section_solve(bins, w))
    print("\n".join(out))


main()
