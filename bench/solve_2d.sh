#!/usr/bin/env bash
# Issue 5 benchmark: solve -> recover -> adapt on the two problems of examples/ at 4400 ± 5%
# elements, side by side: a uniform grid of the same count, Aniso-metric (`aniso solve --method
# metric`), Aniso-HDE (`--method hde`), and FreeFEM's P1 with its `adaptmesh` (BAMG) loop
# (bench/solve_2d.edp: 8 cycles from the same 20x20 grid, err tuned by secant in log-log until the
# final count is within 5% of 4400). Every final mesh + solution is measured by `aniso compare`:
# e_tot = ∫ (u_h − u)² dx against the exact solution (boundary layers) or against a fine P1
# reference computed here (convection–diffusion), and σmax = max longest edge / height.
# Writes the "solve-2d" section of bench/RESULTS.md.
# Usage: bench/solve_2d.sh [ANISO]   (default build/bin/aniso; a Release build)
#   BAMG_HMIN="0 1e-4" bench/solve_2d.sh ...  overrides the hmin variants of FreeFEM's runs on
#   the convection–diffusion problem (0 = adaptmesh's default).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
ANISO=${1:-$root/build/bin/aniso}
ANISO=$(cd "$(dirname "$ANISO")" && pwd)/$(basename "$ANISO")
PY=/usr/bin/python3
command -v FreeFem++ >/dev/null || { echo "installing freefem++"; apt-get install -y freefem++ >/dev/null; }
W=$(mktemp -d); trap 'rm -rf "$W"' EXIT
build_type=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$(dirname "$ANISO")/../CMakeCache.txt" 2>/dev/null || true)
dirty=$(cd "$root" && git status --porcelain --untracked-files=no src apps | wc -l)
[ "$dirty" -gt 0 ] && dirty=" + $dirty modified files in src/ and apps/" || dirty=""
header="Written by \`bench/solve_2d.sh\` on $(date -u +%Y-%m-%d): $(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)), ${build_type:-unknown} build of aniso (\`$(cd "$root" && git rev-parse --short HEAD)\`$dirty), FreeFEM $(dpkg-query -W -f='${Version}' freefem++ 2>/dev/null || echo '?')."

$PY - "$ANISO" "$root" "$W" "$header" "${BAMG_HMIN:-0 1e-6 1e-5 1e-4 1e-3}" >"$W/table.md" <<'PYEOF'
import json, math, os, re, subprocess, sys, time

ANISO, ROOT, W, HEADER, HMINS = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5].split()
EDP = os.path.join(ROOT, "bench", "solve_2d.edp")
TARGET, TOL, CYCLES = 4400, 0.05, 8


def log(msg):
    print(msg, file=sys.stderr, flush=True)


def run(cmd):
    """Runs cmd; returns (CompletedProcess, wall seconds)."""
    t = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True)
    return p, time.monotonic() - t


def in_band(n):
    return abs(n / TARGET - 1) <= TOL


def first_line(text):
    lines = [l.strip() for l in text.splitlines() if l.strip()]
    return lines[0] if lines else ""


def problem_file(src, path, **changes):
    p = json.load(open(src))
    p.update(changes)
    json.dump(p, open(path, "w"), indent=1)
    return path


def graded_mesh(n, path):
    """n x n tensor grid of the unit square graded towards the corner (0, 1), where the
    Dirichlet data of the convection–diffusion problem jump: x_i = (i/n)², y_j = 1 − (1 − j/n)²
    (spacing 1/n² at the corner, 2/n at the far sides); diagonals and refs as square_grid."""
    xs = [(i / n) ** 2 for i in range(n + 1)]
    ys = [1 - ((n - j) / n) ** 2 for j in range(n + 1)]
    vid = lambda i, j: j * (n + 1) + i + 1
    with open(path, "w") as f:
        f.write("MeshVersionFormatted 2\nDimension 2\nVertices\n%d\n" % ((n + 1) ** 2))
        for j in range(n + 1):
            f.write("".join("%.17g %.17g 0\n" % (xs[i], ys[j]) for i in range(n + 1)))
        f.write("Triangles\n%d\n" % (2 * n * n))
        for j in range(n):
            f.write("".join("%d %d %d 0\n%d %d %d 0\n" % (vid(i, j), vid(i + 1, j), vid(i + 1, j + 1),
                                                        vid(i, j), vid(i + 1, j + 1), vid(i, j + 1))
                            for i in range(n)))
        f.write("Edges\n%d\n" % (4 * n))
        f.write("".join("%d %d 1\n" % (vid(i, 0), vid(i + 1, 0)) for i in range(n)))
        f.write("".join("%d %d 2\n" % (vid(n, j), vid(n, j + 1)) for j in range(n)))
        f.write("".join("%d %d 3\n" % (vid(i + 1, n), vid(i, n)) for i in range(n)))
        f.write("".join("%d %d 4\n" % (vid(0, j + 1), vid(0, j)) for j in range(n)))
        f.write("Corners\n4\n%d\n%d\n%d\n%d\nEnd\n" % (vid(0, 0), vid(n, 0), vid(n, n), vid(0, n)))
    return path


def compare(mesh, sol, against):
    """aniso compare MESH SOL against (["--exact", E] or ["--reference", M, S]) → its JSON."""
    p, _ = run([ANISO, "compare", mesh, sol, *against, "--json", "-v", "-1"])
    if p.returncode != 0:
        raise SystemExit("aniso compare %s failed (exit %d): %s" % (mesh, p.returncode, first_line(p.stderr)))
    return json.loads(p.stdout)


def aniso_solve(problem, outdir, extra):
    """One `aniso solve` run: exit code, first stderr line, report (None when nothing was written)."""
    p, wall = run([ANISO, "solve", problem, "-o", outdir, "--json", "-v", "-1", *extra])
    report = json.loads(p.stdout) if p.returncode in (0, 1) and p.stdout.strip() else None
    return {"rc": p.returncode, "msg": first_line(p.stderr), "report": report, "wall": wall,
            "mesh": os.path.join(outdir, "solution.mesh"), "sol": os.path.join(outdir, "u.sol") if os.path.exists(os.path.join(outdir, "u.sol")) else os.path.join(outdir, "solution.sol")}


def aniso_per_cycle(report):
    """Mean seconds per adaptation cycle (all stages, then the adapt stage alone)."""
    cyc = [c for c in report["cycles"] if c["cycle"] <= CYCLES]
    if not cyc:
        return float("nan"), float("nan")
    tot = [sum(c["seconds"].values()) for c in cyc]
    return sum(tot) / len(cyc), sum(c["seconds"]["adapt"] for c in cyc) / len(cyc)


def aniso_at_count(problem, method, stem):
    """aniso solve --method METHOD, its --target corrected (at most 3 more runs) while the final
    count misses 4400 ± 5%; the run closest to 4400 is kept."""
    runs, target = [], TARGET
    for k in range(4):
        extra = ["--method", method] + ([] if target == TARGET else ["--target", "%d" % target])
        r = aniso_solve(problem, "%s_%d" % (stem, k), extra)
        r["target"] = target
        runs.append(r)
        n = r["report"]["elements"] if r["report"] else None
        log("  aniso %s --target %d: %s elements, exit %d %s" % (method, target, n, r["rc"], r["msg"]))
        if n is None or in_band(n):
            break
        target = max(100, round(target * TARGET / n))
    ok = [r for r in runs if r["report"]]
    return min(ok, key=lambda r: abs(math.log(r["report"]["elements"] / TARGET))) if ok else runs[-1], runs


def ff_run(which, err, hmin, supg, start, stem, cycles=CYCLES):
    """One FreeFEM run of bench/solve_2d.edp; its own output files, so no run is repeated."""
    mesh, sol = stem + ".mesh", stem + ".sol"
    p, wall = run(["FreeFem++", "-nw", "-v", "0", EDP, str(which), repr(err), str(cycles), repr(hmin),
                   str(supg), start, mesh, sol])
    out = p.stdout + p.stderr
    cycles = [(int(a), int(b), float(c), float(d)) for a, b, c, d in
              re.findall(r"CYCLE (\d+) ELEMENTS (\d+) SECONDS (\S+) SOLVE \S+ ADAPT (\S+)", out)]
    m = re.search(r"^ELEMENTS (\d+)", out, re.M)
    ok = p.returncode == 0 and m is not None and os.path.exists(sol)
    msg = ""
    if not ok:
        lines = [l.strip() for l in out.splitlines() if "rror" in l]
        msg = "exit %d at cycle %d: %s" % (p.returncode, len(cycles) + 1, lines[0] if lines else first_line(out))
    return {"ok": ok, "n": int(m.group(1)) if ok else None, "err": err, "cycles": cycles, "wall": wall,
            "mesh": mesh, "sol": sol, "msg": msg,
            "seconds": float(re.search(r"^SECONDS (\S+)", out, re.M).group(1)) if ok else None}


def next_err(samples):
    """Secant in (ln err, ln n) towards ln 4400: between the closest counts on either side once
    the target is bracketed (a failed run counting as 'too many', err too small), else from the
    last two runs (slope −1 with one). None when the bracket has shrunk below 1% in err."""
    ok = [(s["err"], s["n"]) for s in samples if s["ok"]]
    below = [x for x in ok if x[1] < TARGET]
    above = [x for x in ok if x[1] > TARGET] + [(s["err"], math.inf) for s in samples if not s["ok"]]
    if below and above:
        # the tightest bracket if n(err) decreases: the largest err with too many elements, the
        # smallest larger err with too few (BAMG's count is not always monotone)
        hi = max(above, key=lambda x: x[0])
        lo = min([x for x in below if x[0] > hi[0]] or below, key=lambda x: x[0])
        if abs(math.log(lo[0] / hi[0])) < math.log(1.01):
            return None
        t = 0.5
        if hi[1] < math.inf:
            t = (math.log(TARGET) - math.log(hi[1])) / (math.log(lo[1]) - math.log(hi[1]))
            t = min(0.85, max(0.15, t))
        err = math.exp(math.log(hi[0]) + t * (math.log(lo[0]) - math.log(hi[0])))
        return None if any(abs(err / s["err"] - 1) < 1e-3 for s in samples) else err
    last = samples[-1]
    if not last["ok"]:
        return last["err"] * 2
    slope = -1.0
    if len(ok) >= 2 and ok[-1][0] != ok[-2][0] and ok[-1][1] != ok[-2][1]:
        slope = (math.log(ok[-1][1]) - math.log(ok[-2][1])) / (math.log(ok[-1][0]) - math.log(ok[-2][0]))
        if not (-3 < slope < -0.2):
            slope = -1.0
    step = math.exp((math.log(TARGET) - math.log(ok[-1][1])) / slope)
    return ok[-1][0] * min(4, max(0.25, step))


def ff_tune(which, hmin, supg, start, stem, err0=0.005):
    samples, err = [], err0
    for k in range(14):
        s = ff_run(which, err, hmin, supg, start, "%s_%d" % (stem, k))
        samples.append(s)
        log("  bamg hmin %s supg %d err %.4g: %s" % (hmin, supg, err, s["n"] if s["ok"] else s["msg"]))
        if s["ok"] and in_band(s["n"]):
            break
        err = next_err(samples)
        if err is None:
            break
    ok = [s for s in samples if s["ok"]]
    best = min(ok, key=lambda s: abs(math.log(s["n"] / TARGET))) if ok else samples[-1]
    return best, samples


def fmt(v, spec="%.3g"):
    return "—" if v is None or (isinstance(v, float) and not math.isfinite(v)) else spec % v


def row(name, measured, wall, per_cycle, notes):
    m = measured
    return "| %s | %s | %s | %s | %s | %s | %s |" % (
        name, m["elements"] if m else "—", fmt(m["e_tot"] if m else None, "%.3e"),
        fmt(m["sigma_max"] if m else None, "%.4g"), fmt(wall, "%.2f"), per_cycle, notes)


def cycle_cell(total, adapt):
    return "—" if not math.isfinite(total) else "%.3f (adapt %.3f)" % (total, adapt)


def aniso_row(name, best, runs, against):
    r = best["report"]
    m = compare(best["mesh"], best["sol"], against) if r else None
    notes = []
    if best["target"] != TARGET:
        notes.append("`--target %d`" % best["target"])
    if len(runs) > 1:
        notes.append("%d runs: %s" % (len(runs), ", ".join(
            "%s→%s" % (x["target"], x["report"]["elements"] if x["report"] else "exit %d" % x["rc"]) for x in runs)))
    if best["rc"] != 0:
        notes.append("exit %d: %s" % (best["rc"], best["msg"].replace("|", "/")))
    if m and not in_band(m["elements"]):
        notes.append("**count outside 4400 ± 5%**")
    per = cycle_cell(*aniso_per_cycle(r)) if r else "—"
    return row(name, m, best["wall"], per, "; ".join(notes)), m


def same_discretisation(src, mesh, sol):
    """∫ (u_FreeFEM − u_Aniso)² with Aniso's P1 (+ SUPG auto) solved on FreeFEM's final mesh."""
    stem = mesh[:-len(".mesh")]
    pf = problem_file(src, stem + "_aniso.json", mesh=os.path.basename(mesh))
    r = aniso_solve(pf, stem + "_aniso", ["--cycles", "0"])
    if r["rc"] != 0:
        return "Aniso's solve on this mesh: exit %d %s" % (r["rc"], r["msg"])
    return "Aniso's P1 + SUPG on this mesh: ∫ (u_FreeFEM − u_Aniso)² = %.1e" % compare(
        mesh, sol, ["--reference", r["mesh"], r["sol"]])["e_tot"]


def bamg_row(name, best, samples, against, check_src=None):
    m = compare(best["mesh"], best["sol"], against) if best["ok"] else None
    notes = ["err %.4g, %d tuning runs" % (best["err"], len(samples))]
    if m and check_src:
        notes.append(same_discretisation(check_src, best["mesh"], best["sol"]))
    fails = [s for s in samples if not s["ok"]]
    if fails:
        notes.append("%d failed: err ≤ %.3g: %s" % (len(fails), max(s["err"] for s in fails),
                                                    fails[-1]["msg"].replace("|", "/")))
    if m and not in_band(m["elements"]):
        notes.append("**no err gives 4400 ± 5%%: closest %d**" % m["elements"])
    per = "—"
    if best["ok"] and best["cycles"]:
        c = best["cycles"]
        per = cycle_cell(sum(x[2] for x in c) / len(c), sum(x[3] for x in c) / len(c))
    return row(name, m, best["wall"], per, "; ".join(notes)), m


def verdict(name_a, ma, candidates, what):
    """One comparison line: Aniso's e_tot (ma, at 4400 ± 5%) against the best of candidates."""
    if not candidates:
        return "  - %s: no FreeFEM-BAMG run reached 4400 ± 5%%: no comparison." % what
    if not ma or not in_band(ma["elements"]):
        return "  - %s: %s did not reach 4400 ± 5%%: **not met**." % (what, name_a)
    e, name = min(candidates)
    return "  - %s: %s %.3e (%d elements) vs %s %.3e: %s (ratio %.2f)." % (
        what, name_a, ma["e_tot"], ma["elements"], name, e, "met" if ma["e_tot"] <= e else "**not met**",
        ma["e_tot"] / e)


def acceptance(res):
    a, b = res["aniso"], res["bamg"]
    lines = ["- " + res["name"] + ":"]
    given = [(m["e_tot"], lbl, m) for lbl, m in (("Aniso-metric", a["metric"]), ("Aniso-HDE", a["hde"]))
             if m and in_band(m["elements"])]
    best = min(given, key=lambda x: x[0]) if given else (None, "Aniso-metric and Aniso-HDE", None)
    lines.append(verdict(best[1], best[2], b["galerkin"] + b["supg"],
                         "as asked (the problem files as given, against the best FreeFEM-BAMG run of any variant)"))
    lines.append(verdict("Aniso-metric", a["metric"], b["supg"],
                         "same discrete problem, P1 + SUPG (auto)"))
    lines.append(verdict("Aniso-metric Galerkin", a["metric-galerkin"], b["galerkin"],
                         "same discrete problem, Galerkin"))
    mm, mh = a["metric"], a["hde"]
    if mm and mh:
        ratio = mh["e_tot"] / mm["e_tot"]
        band = "" if in_band(mh["elements"]) else " (HDE at %d elements, outside the band)" % mh["elements"]
        lines.append("  - Aniso-HDE / Aniso-metric e_tot = %.3g%s: %s (≤ 2 asked)." % (
            ratio, band, "met" if ratio <= 2 and in_band(mh["elements"]) else "**not met**"))
    else:
        lines.append("  - Aniso-HDE produced no solution: **not met**.")
    return lines


def main():
    ex = os.path.join(ROOT, "examples")
    start = os.path.join(W, "s20.mesh")
    run([ANISO, "generate", "square", "20", "-o", start])
    out = [HEADER, ""]
    out += ["Per problem: 4400 ± 5% elements, 8 adaptation cycles from the 20x20 grid (`aniso generate square 20`, the",
            "same file for FreeFEM), then a last solve on the final mesh. e_tot = ∫ (u_h − u)² dx and σmax = max over",
            "triangles of longest edge / height on it, both by `aniso compare` (degree-8 rule on 16 sub-triangles per",
            "element) for every tool. Whole command: wall seconds of the run kept (read, 8 cycles, write). Per cycle:",
            "mean over the 8 adaptation cycles of solve + recover + metric + adapt + transfer (Aniso, wall clock of its",
            "stages) or of solve + adaptmesh (FreeFEM, CPU `clock()`; its solve includes the SUPG τ loop written in",
            "the FreeFEM language), with the adaptation step alone in brackets. Aniso: the problem files as given",
            "(`\"supg\": \"auto\"`: SUPG on every cell as soon as one cell has Pe > 1), and the same with `\"supg\": \"off\"`",
            "(plain Galerkin); `--target` corrected when a count missed the band (stated). FreeFEM: bench/solve_2d.edp,",
            "`adaptmesh(Th, u, err=ε, nbvx=100000)` with its defaults otherwise (`hmin` where stated), ε tuned by",
            "secant in log-log; Galerkin P1 (how the issue's FreeFEM figures were measured: its 1.2e-2 for the uniform",
            "47x47 grid is the Galerkin figure below) and P1 + SUPG with Aniso's τ and rule (the same discrete problem",
            "as Aniso's: same mesh → same solution, checked in the notes). adaptmesh's default hmin lets BAMG refine",
            "into the corner singularity of the convection–diffusion data every cycle until it aborts, hence the hmin",
            "variants there."]
    # --- reference of the convection–diffusion problem
    t = time.monotonic()
    refs = {}
    for n in (500, 250):
        mesh = graded_mesh(n, os.path.join(W, "graded%d.mesh" % n))
        pf = problem_file(os.path.join(ex, "convection_diffusion.json"), os.path.join(W, "ref%d.json" % n),
                          mesh=os.path.basename(mesh))
        r = aniso_solve(pf, os.path.join(W, "ref%d" % n), ["--cycles", "0"])
        if r["rc"] != 0:
            raise SystemExit("reference solve failed: " + r["msg"])
        refs[n] = r
    ref_seconds = time.monotonic() - t
    REF = ["--reference", refs[500]["mesh"], refs[500]["sol"]]
    coarse = compare(refs[250]["mesh"], refs[250]["sol"], REF)
    upf = problem_file(os.path.join(ex, "convection_diffusion.json"), os.path.join(W, "u500.json"), mesh={"square": 500})
    u500 = aniso_solve(upf, os.path.join(W, "u500"), ["--cycles", "0"])
    uni500 = compare(u500["mesh"], u500["sol"], REF)
    log("reference: graded 250 against 500: %.3e; uniform 500: %.3e" % (coarse["e_tot"], uni500["e_tot"]))

    exact_bl = json.load(open(os.path.join(ex, "boundary_layers.json")))["exact"]
    problems = [
        ("Convection–diffusion (examples/convection_diffusion.json), against the P1 reference", "convection_diffusion.json", 1, REF, HMINS),
        ("Two boundary layers (examples/boundary_layers.json), against the exact solution", "boundary_layers.json", 2, ["--exact", exact_bl], ["0"]),
    ]
    verdicts = []
    for title, pfile, which, against, hmins in problems:
        log(title)
        src = os.path.join(ex, pfile)
        tag = pfile.split(".")[0]
        out += ["", "### " + title, "",
                "| method | elements | e_tot | σmax | whole command (s) | s per cycle | notes |",
                "|---|---|---|---|---|---|---|"]
        # uniform grid of the same count, solved by both tools on the same mesh file
        k = round(math.sqrt(TARGET / 2))
        ur = aniso_solve(problem_file(src, os.path.join(W, tag + "_u.json"), mesh={"square": k}),
                         os.path.join(W, tag + "_u"), ["--cycles", "0"])
        um = compare(ur["mesh"], ur["sol"], against)
        umesh = os.path.join(W, "s%d.mesh" % k)
        run([ANISO, "generate", "square", str(k), "-o", umesh])
        checks = []
        for supg in (0, 1):
            f = ff_run(which, 0.01, 0, supg, umesh, os.path.join(W, "%s_ffu%d" % (tag, supg)), cycles=0)
            fm = compare(f["mesh"], f["sol"], against)
            d = compare(f["mesh"], f["sol"], ["--reference", ur["mesh"], ur["sol"]])
            checks.append("FreeFEM %s e_tot %.3e (∫ (u_FreeFEM − u_Aniso)² = %.1e)" %
                          ("Galerkin" if supg == 0 else "+ SUPG", fm["e_tot"], d["e_tot"]))
        out.append(row("uniform %dx%d (Aniso P1)" % (k, k), um, ur["wall"], "—",
                       "same grid: " + "; ".join(checks)))
        res = {"name": title.split(" (")[0], "aniso": {}, "bamg": {"galerkin": [], "supg": []}}
        for label, method, pf, key in (
                ("Aniso-metric", "metric", src, "metric"),
                ("Aniso-HDE", "hde", src, "hde"),
                ("Aniso-metric, `\"supg\": \"off\"` (Galerkin)", "metric",
                 problem_file(src, os.path.join(W, tag + "_galerkin.json"), supg="off"), "metric-galerkin")):
            best, runs = aniso_at_count(pf, method, os.path.join(W, "%s_%s" % (tag, key)))
            line, res["aniso"][key] = aniso_row(label, best, runs, against)
            out.append(line)
        for supg in (0, 1):
            for hmin in hmins:
                h = float(hmin)
                best, samples = ff_tune(which, h, supg, start, os.path.join(W, "%s_ff%d_%s" % (tag, supg, hmin)))
                name = "FreeFEM-BAMG, %s%s" % ("Galerkin" if supg == 0 else "SUPG", ", hmin %s" % hmin if h > 0 else "")
                line, m = bamg_row(name, best, samples, against, src if supg == 1 else None)
                out.append(line)
                if m and in_band(m["elements"]):
                    res["bamg"]["supg" if supg else "galerkin"].append((m["e_tot"], name))
        verdicts.append(res)

    out += ["", "### Reference solution of the convection–diffusion problem", "",
            "P1 by `aniso solve --cycles 0` on a 500x500 tensor grid graded towards the corner (0, 1), where the",
            "Dirichlet data jump (x = s², y = 1 − (1 − t)²: spacing 4e-6 at the corner, 4e-3 at the far sides; 500 000",
            "triangles, σmax ~1000), cached for the run; %.1f s for it and the 250x250 grid of the same family." % ref_seconds,
            "The 2x coarser graded grid against it: e_tot %.2e; a uniform 500x500 grid (the same size) against it:" % coarse["e_tot"],
            "%.2e — as large as the adapted meshes' errors, because the corner singularity costs a uniform grid" % uni500["e_tot"],
            "e_tot ∝ h², hence the grading. On the graded grids e_tot ∝ h⁴, so the reference's own error is about",
            "1/16 of the coarser grid's, %.1e, which moves a compared e_tot E by at most 2√(E·e_ref): ±%.0f%% at" % (
                coarse["e_tot"] / 16, 100 * 2 * math.sqrt(coarse["e_tot"] / 16 / 7e-8)),
            "E = 7e-8. Not finer: at 1000x1000 (2M triangles, 19 s) the BiCGSTAB solution (relative residual 1e-10)",
            "was 1.7e-10 from a direct (FreeFEM/UMFPACK) solve on the same grid, while the direct 500x500 and",
            "1000x1000 solutions differ by 1.5e-11 (one-off measurements, not re-run by this script)."]
    out += ["", "### Acceptance (issue 5)", ""]
    for res in verdicts:
        out += acceptance(res)
    print("\n".join(out))


main()
PYEOF
cat "$W/table.md"
$PY "$here/update_section.py" solve-2d "$W/table.md"
