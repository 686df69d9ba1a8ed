#!/usr/bin/env bash
# Flight-code evidence for ffcore, from one command (docs/flight-evidence.md):
#   scripts/flight_report.sh [--checks LIST] [--targets LIST]
#     --checks   comma-separated subset of footprint,stack,deps,misra,precision (default all)
#     --targets  comma-separated subset of host,aarch64-linux-gnu,arm-linux-gnueabihf,
#                riscv64-linux-gnu,powerpc-linux-gnu,cortex-m4f,cortex-m7 (default all)
# For every target it builds libffcore.a (Release, default configuration, FF_REAL=double)
# in build/flight-TARGET with -fstack-usage -fcallgraph-info=su added to CMAKE_C_FLAGS
# (through CFLAGS on a fresh configure, so the toolchain file's CPU flags are kept), then
#  1. footprint: text/data/bss of the archive (the target's `size`, per object and summed)
#     and sizeof of every public typedef (FfOrbit, FfEoWork, FfPmpWork, ...), read back
#     with the target's `nm -S` from an object holding `char ff_sizeof_X[sizeof(X)]`
#     (compiled only, never run, so it works on bare metal too);
#  2. stack: worst case per public function = own frame (.su) + deepest callee chain
#     (.ci call graph); fails on recursion, a dynamic/bounded frame, an indirect call, or a
#     worst case above the target's budget;
#  3. deps: scripts/check_symbols.sh with the target's nm/objdump (libm and compiler
#     builtins only, plus the target's documented compiler-runtime helpers; no writable data);
#  4. misra: cppcheck 2.10 --addon=misra plus --enable=warning,style,portability,performance
#     over c/src and c/include (generated ff_config.h on the include path), counted per rule
#     and matched against the deviations of docs/misra-deviations.md; clang-tidy with
#     bugprone-*, cert-*, misc-* minus the documented exclusions;
#  5. precision: the validation dump (firmware/main.c) with FF_REAL=float on the host and as
#     the Cortex-M4F firmware image (qemu-system-arm), against the double host dump.
# Writes build/flight-report/report.md (also printed) and build/flight-report/report.json.
# Exit status 0 only if every selected check passed.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"

all_targets=(host aarch64-linux-gnu arm-linux-gnueabihf riscv64-linux-gnu powerpc-linux-gnu
             cortex-m4f cortex-m7)
checks="footprint,stack,deps,misra,precision"
targets_csv="$(IFS=,; echo "${all_targets[*]}")"
while [ "$#" -gt 0 ]; do
  case "$1" in
    --checks) checks="$2"; shift 2 ;;
    --targets) targets_csv="$2"; shift 2 ;;
    -h|--help) sed -n '2,27p' "$0"; exit 0 ;;
    *) echo "flight_report: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
IFS=, read -r -a targets <<<"$targets_csv"
for t in "${targets[@]}"; do
  case " ${all_targets[*]} " in *" $t "*) ;; *) echo "flight_report: unknown target '$t'" >&2; exit 2 ;; esac
done
for c in ${checks//,/ }; do
  case "$c" in footprint|stack|deps|misra|precision) ;; *) echo "flight_report: unknown check '$c'" >&2; exit 2 ;; esac
done
has_check() { case ",$checks," in *",$1,"*) return 0 ;; *) return 1 ;; esac; }

out=build/flight-report
rm -rf "$out"
mkdir -p "$out"
jobs="$(nproc 2>/dev/null || echo 2)"
if [ -x .venv/bin/python ]; then py=.venv/bin/python; else py=python3; fi
log() { echo "flight_report: $*" >&2; }
t_start=$(date +%s)

toolchain_of() { if [ "$1" = host ]; then echo toolchains/host-gcc.cmake; else echo "toolchains/$1.cmake"; fi; }
cache_get() { sed -n "s/^$2:[A-Z]*=//p" "$1/CMakeCache.txt" | head -1; }

# Compiler-runtime helpers a target's compiler emits calls to, beyond the host allow-list
# of scripts/check_symbols.sh (docs/flight-evidence.md, "Dependencies").
extra_allowed_of() {
  case "$1" in
    cortex-m4f) # fpv4-sp-d16 has no double-precision unit: libgcc's AEABI soft-double
      echo '__aeabi_(dadd|dsub|drsub|dmul|ddiv|dcmp(eq|lt|le|ge|gt|un)|cdcmp(le|eq)|cdrcmple|d2iz|d2uiz|i2d|ui2d|f2d|d2f)' ;;
    arm-linux-gnueabihf) # Debian's armhf gcc builds position-independent code: reading the
      # Gauss-Legendre tables of ff_quad.c from another unit goes through the GOT, whose anchor
      # the linker defines (not a library)
      echo '_GLOBAL_OFFSET_TABLE_' ;;
    *) echo '' ;;
  esac
}

# ----------------------------------------------------------------------------------------
# Per-target library builds (footprint, stack, deps share them)
# ----------------------------------------------------------------------------------------
types="$(grep -ho '^} *Ff[A-Za-z0-9_]* *;' c/include/ffcore/*.h | sed 's/[} ;]//g' | sort -u)"
if has_check footprint || has_check stack || has_check deps || has_check misra; then
  for t in "${targets[@]}"; do
    b="build/flight-$t"
    d="$out/$t"
    mkdir -p "$d"
    log "$t: building libffcore.a in $b"
    rm -rf "$b"
    if ! CFLAGS="-fstack-usage -fcallgraph-info=su" cmake -S . -B "$b" -G Ninja \
         -DCMAKE_TOOLCHAIN_FILE="$(toolchain_of "$t")" -DCMAKE_BUILD_TYPE=Release \
         -DFF_BUILD_TESTS=OFF -DFF_BUILD_BENCH=OFF >"$d/configure.log" 2>&1 ||
       ! cmake --build "$b" -j "$jobs" --target ffcore >"$d/build.log" 2>&1; then
      log "$t: build FAILED (see $d/configure.log, $d/build.log)"
      echo "build failed" >"$d/build_failed"
      continue
    fi
    nm_tool="$(cache_get "$b" CMAKE_NM)"
    objdump_tool="$(cache_get "$b" CMAKE_OBJDUMP)"
    size_tool="${nm_tool%nm}size"
    cc="$(sed -n 's/^set(CMAKE_C_COMPILER "\(.*\)")$/\1/p' "$b"/CMakeFiles/*/CMakeCCompiler.cmake | head -1)"
    cflags="$(cache_get "$b" CMAKE_C_FLAGS) $(cache_get "$b" CMAKE_C_FLAGS_RELEASE)"
    cflags="${cflags//-fstack-usage/}"
    cflags="${cflags//-fcallgraph-info=su/}"
    printf '%s\n' "$cc" "$nm_tool" "$size_tool" "$objdump_tool" "$cflags" >"$d/tools.txt"
    cp "$b/libffcore.a" "$d/"
    if has_check footprint; then
      "$size_tool" --format=berkeley -t "$b/libffcore.a" >"$d/size.txt" 2>&1
      "$size_tool" -A "$b/libffcore.a" >"$d/size-sections.txt" 2>&1
      {
        echo '#include "ffcore/ffcore.h"'
        for ty in $types; do echo "char ff_sizeof_${ty}[sizeof(${ty})];"; done
      } >"$d/sizeof.c"
      # shellcheck disable=SC2086 # cflags is a word list
      if "$cc" $cflags -std=c99 -fno-common -Ic/include -I"$b/generated/include" \
           -c "$d/sizeof.c" -o "$d/sizeof.o" >"$d/sizeof.log" 2>&1; then
        "$nm_tool" -S --defined-only "$d/sizeof.o" |
          awk '$NF ~ /^ff_sizeof_/ {n = $NF; sub(/^ff_sizeof_/, "", n); print n, $2}' \
          >"$d/sizeof.txt"
      else
        log "$t: sizeof object FAILED to compile (see $d/sizeof.log)"
      fi
    fi
    if has_check stack; then
      find "$b/CMakeFiles/ffcore.dir" -name '*.ci' -exec cat {} + >"$d/callgraph.ci"
      find "$b/CMakeFiles/ffcore.dir" -name '*.su' -exec cat {} + >"$d/stack.su"
    fi
    if has_check deps; then
      NM="$nm_tool" OBJDUMP="$objdump_tool" FF_SYMBOLS_EXTRA_ALLOWED="$(extra_allowed_of "$t")" \
        bash scripts/check_symbols.sh "$b/libffcore.a" >"$d/deps.txt" 2>&1
      echo $? >"$d/deps.rc"
    fi
  done
fi

# ----------------------------------------------------------------------------------------
# MISRA C:2012 (cppcheck misra addon), cppcheck's own warnings, clang-tidy
# ----------------------------------------------------------------------------------------
if has_check misra; then
  m="$out/misra"
  mkdir -p "$m"
  cfg_inc="build/flight-host/generated/include"
  if [ ! -f "$cfg_inc/ffcore/ff_config.h" ]; then
    cfg_inc="$m/generated"
    cmake -S . -B "$m/cfg" -DFF_BUILD_TESTS=OFF -DFF_BUILD_BENCH=OFF >/dev/null 2>&1
    cfg_inc="$m/cfg/generated/include"
  fi
  mkdir -p "$m/cache"
  if command -v cppcheck >/dev/null; then
    log "misra: cppcheck $(cppcheck --version | awk '{print $2}') --addon=misra over c/src c/include"
    cppcheck --version >"$m/cppcheck.version"
    cppcheck --addon=misra --std=c99 --language=c --enable=warning,style,portability,performance \
      --inline-suppr --quiet -j "$jobs" --cppcheck-build-dir="$m/cache" \
      --suppress=missingIncludeSystem -I c/include -I "$cfg_inc" -I c/src \
      --template='{file}:{line}:{severity}:{id}:{message}' c/src c/include \
      2>"$m/cppcheck.txt" >/dev/null
    echo $? >"$m/cppcheck.rc"
  else
    log "misra: cppcheck not found: install the Debian package cppcheck (scripts/setup_cross.sh does)"
  fi
  if command -v clang-tidy >/dev/null; then
    # Exclusions (docs/flight-evidence.md): easily-swappable-parameters (numerical C API:
    # (theta, ...) and array arguments of one type by design); implicit-widening-of-
    # multiplication-result (int index products bounded by FF_MAX_* limits checked at
    # configure time; the ptrdiff_t cast it asks for would break MISRA 10.x essential types);
    # branch-clone (ordered argument-check chains: two preconditions that map to one status
    # stay separate branches so the documented order of the checks is the code).
    tidy_checks='-*,bugprone-*,cert-*,misc-*,-bugprone-easily-swappable-parameters,-bugprone-implicit-widening-of-multiplication-result,-bugprone-branch-clone'
    echo "$tidy_checks" >"$m/clang-tidy.checks"
    clang-tidy --version | sed -n 's/.*version \([0-9.]*\).*/\1/p' | head -1 >"$m/clang-tidy.version"
    log "misra: clang-tidy $(cat "$m/clang-tidy.version") ($tidy_checks)"
    clang-tidy --quiet --checks="$tidy_checks" c/src/*.c -- -std=c99 -Ic/include -I"$cfg_inc" -Ic/src \
      >"$m/clang-tidy.txt" 2>"$m/clang-tidy.stderr"
    echo $? >"$m/clang-tidy.rc"
  else
    log "misra: clang-tidy not found: install the Debian package clang-tidy (scripts/setup_cross.sh does)"
  fi
fi

# ----------------------------------------------------------------------------------------
# Precision: FF_REAL=float dumps (host, Cortex-M4F firmware) against the double host dump
# ----------------------------------------------------------------------------------------
if has_check precision; then
  p="$out/precision"
  mkdir -p "$p"
  run_host_dump() { # REAL DIR OUT
    rm -rf "$2"
    cmake -S . -B "$2" -G Ninja -DCMAKE_TOOLCHAIN_FILE=toolchains/host-gcc.cmake \
      -DCMAKE_BUILD_TYPE=Release -DFF_REAL="$1" -DFF_BUILD_TESTS=OFF -DFF_BUILD_BENCH=OFF \
      >"$3.log" 2>&1 &&
      cmake --build "$2" -j "$jobs" --target ff_validation_dump >>"$3.log" 2>&1 &&
      "$2/firmware/ff_validation_dump" >"$3" 2>>"$3.log"
  }
  log "precision: host double and float dumps"
  run_host_dump double build/flight-prec-host-double "$p/host-double.txt" || log "precision: host double dump FAILED"
  run_host_dump float build/flight-prec-host-float "$p/host-float.txt" || log "precision: host float dump FAILED"
  log "precision: Cortex-M4F float firmware under qemu-system-arm (mps2-an386)"
  b=build/flight-prec-cortex-m4f-float
  rm -rf "$b"
  if cmake -S . -B "$b" -G Ninja -DCMAKE_TOOLCHAIN_FILE=toolchains/cortex-m4f.cmake \
       -DCMAKE_BUILD_TYPE=Release -DFF_REAL=float >"$p/cortex-m4f-float.txt.log" 2>&1 &&
     cmake --build "$b" -j "$jobs" >>"$p/cortex-m4f-float.txt.log" 2>&1; then
    t0=$(date +%s%N)
    timeout "${FF_FIRMWARE_TIMEOUT_S:-600}" qemu-system-arm -M mps2-an386 -cpu cortex-m4 \
      -nographic -monitor none -semihosting-config enable=on,target=native \
      -kernel "$b/firmware/ff_validation_mps2-an386.elf" </dev/null >"$p/cortex-m4f-float.txt" 2>&1
    echo $? >"$p/cortex-m4f-float.rc"
    echo $(( ($(date +%s%N) - t0) / 1000000 )) >"$p/cortex-m4f-float.ms"
    arm-none-eabi-size "$b/firmware/ff_validation_mps2-an386.elf" >"$p/cortex-m4f-float.size" 2>&1
  else
    log "precision: Cortex-M4F float build FAILED (see $p/cortex-m4f-float.txt.log)"
  fi
fi

# ----------------------------------------------------------------------------------------
# Analysis, report.md and report.json
# ----------------------------------------------------------------------------------------
FF_REPORT_OUT="$out" FF_REPORT_CHECKS="$checks" FF_REPORT_TARGETS="${targets[*]}" \
FF_REPORT_SECONDS="$(( $(date +%s) - t_start ))" "$py" - <<'PYEOF'
import collections, fnmatch, glob, json, math, os, re, sys
sys.path.insert(0, "scripts")
import compare_dump  # noqa: E402  (parse, group_of)

out = os.environ["FF_REPORT_OUT"]
checks = os.environ["FF_REPORT_CHECKS"].split(",")
targets = os.environ["FF_REPORT_TARGETS"].split()
root = os.getcwd()
# Stack budgets [bytes] for the worst public call chain of ffcore's own frames
# (docs/flight-evidence.md "Stack": why 12 KiB, and what a 4 KiB task stack would need).
BUDGET = {t: 12288 for t in targets}
md, failures = [], []
rep = {"checks": checks, "targets": {}, "failures": failures}


def rd(path, default=""):
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            return f.read()
    except OSError:
        return default


def public_functions():
    names = []
    for h in sorted(glob.glob("c/include/ffcore/*.h")):
        names += re.findall(r"^FfStatus\s+(ff_[a-z0-9_]+)\s*\(", rd(h), re.M)
    return sorted(set(names))


PUBLIC = public_functions()

# ---------------------------------------------------------------- footprint
if "footprint" in checks:
    md += ["## 1. Footprint (libffcore.a, Release, default configuration, FF_REAL=double)", "",
           "| target | text | data | bss | total |", "| --- | ---: | ---: | ---: | ---: |"]
    objs_all, sizes_all = {}, {}
    for t in targets:
        d = f"{out}/{t}"
        tr = rep["targets"].setdefault(t, {})
        if os.path.exists(f"{d}/build_failed"):
            failures.append(f"{t}: build failed")
            md.append(f"| {t} | build failed | | | |")
            continue
        objs, tot = {}, None
        for line in rd(f"{d}/size.txt").splitlines():
            p = line.split()
            if len(p) >= 6 and p[0].isdigit():
                name = p[5] if p[5] != "(TOTALS)" else None
                vals = dict(text=int(p[0]), data=int(p[1]), bss=int(p[2]))
                if name is None:
                    tot = vals
                else:
                    objs[re.sub(r"\.c\.o(bj)?$", "", os.path.basename(name.split(" ")[0]))] = vals
        if tot is None:
            failures.append(f"{t}: size gave no totals")
            continue
        # writable sections proper; Berkeley "data" also counts PowerPC's .got2 (address
        # constants filled in at link/load time, like .data.rel.ro): reported, not failed
        writable, relro = 0, 0
        for line in rd(f"{d}/size-sections.txt").splitlines():
            p = line.split()
            if len(p) >= 2 and p[1].isdigit() and p[0].startswith("."):
                if re.match(r"^\.(got2|data\.rel\.ro)", p[0]):
                    relro += int(p[1])
                elif re.match(r"^\.(data|bss|sdata|sbss|tdata|tbss)(\.|$)", p[0]):
                    writable += int(p[1])
        if writable:
            failures.append(f"{t}: libffcore.a has {writable} bytes in writable data sections")
        tot_note = f" ({relro} of data: .got2/.data.rel.ro)" if relro else ""
        tr["footprint"] = {"total": tot, "objects": objs, "writable_bytes": writable, "got2_relro_bytes": relro}
        objs_all[t] = objs
        md.append(f"| {t} | {tot['text']} | {tot['data']}{tot_note} | {tot['bss']} | {sum(tot.values())} |")
        sz = {}
        for line in rd(f"{d}/sizeof.txt").splitlines():
            n, v = line.split()
            sz[n] = int(v, 16)
        if not sz:
            failures.append(f"{t}: no sizeof figures")
        tr["sizeof"] = sz
        sizes_all[t] = sz
    if objs_all:
        names = sorted({o for v in objs_all.values() for o in v})
        md += ["", "text bytes per object:", "", "| object | " + " | ".join(objs_all) + " |",
               "| --- |" + " ---: |" * len(objs_all)]
        for o in names:
            md.append(f"| {o} | " + " | ".join(str(objs_all[t].get(o, {}).get("text", "-")) for t in objs_all) + " |")
    if sizes_all:
        tys = sorted({n for v in sizes_all.values() for n in v}, key=lambda n: -max(v.get(n, 0) for v in sizes_all.values()))
        md += ["", "sizeof of the public types [bytes] (compile-time, from `char ff_sizeof_X[sizeof(X)]` read back with nm -S):",
               "", "| type | " + " | ".join(sizes_all) + " |", "| --- |" + " ---: |" * len(sizes_all)]
        for n in tys:
            md.append(f"| {n} | " + " | ".join(str(sizes_all[t].get(n, "-")) for t in sizes_all) + " |")
    md.append("")

# ---------------------------------------------------------------- stack
if "stack" in checks:
    md += ["## 2. Stack (worst case per public function: own frames from -fstack-usage + call graph from -fcallgraph-info=su)", ""]
    node_re = re.compile(r'node: \{ title: "([^"]+)" label: "([^"]*)"')
    edge_re = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
    summary = []
    for t in targets:
        d = f"{out}/{t}"
        tr = rep["targets"].setdefault(t, {})
        text = rd(f"{d}/callgraph.ci")
        if not text:
            if not os.path.exists(f"{d}/build_failed"):
                failures.append(f"{t}: no call graph")
            continue
        frame, qual, ext, callees = {}, {}, set(), collections.defaultdict(set)
        for title, label in node_re.findall(text):
            m = re.search(r"\\n(\d+) bytes \(([a-z,]+)\)", label)
            if m:
                frame[title] = int(m.group(1))
                qual[title] = m.group(2)
            else:
                ext.add(title)
        for s, tg in edge_re.findall(text):
            callees[s].add(tg)
        problems, bounded = [], []
        for f, q in qual.items():
            if q == "dynamic,bounded":
                bounded.append(re.sub(r"^.*:", "", f))  # GCC: the figure is an upper bound
            elif q != "static":
                problems.append(f"{f}: frame is {q}")
        for s, cs in callees.items():
            for c in cs:
                if "indirect" in c:
                    problems.append(f"{s}: indirect call ({c})")
        external = sorted(e for e in ext if e not in frame)
        memo, onpath = {}, set()

        def worst(f, depth=0):
            if f in memo:
                return memo[f]
            if f not in frame:
                return (0, [f + " (external)"])
            if f in onpath or depth > 200:
                problems.append(f"recursion through {f}")
                return (0, [f])
            onpath.add(f)
            best = (0, [])
            for c in sorted(callees.get(f, ())):
                r = worst(c, depth + 1)
                if r[0] > best[0] or not best[1]:
                    best = r
            onpath.discard(f)
            memo[f] = (frame[f] + best[0], [f] + best[1])
            return memo[f]

        res = {}
        for f in PUBLIC:
            if f in frame:
                b, path = worst(f)
                res[f] = {"bytes": b, "own": frame[f], "path": [re.sub(r"^.*:", "", x) for x in path]}
        missing = [f for f in PUBLIC if f not in frame]
        budget = BUDGET[t]
        over = {f: v for f, v in res.items() if v["bytes"] > budget}
        for f, v in over.items():
            problems.append(f"{f}: {v['bytes']} B over the {budget} B budget")
        wf = max(res, key=lambda f: res[f]["bytes"]) if res else None
        tr["stack"] = {"budget": budget, "functions": res, "external_leaves": external,
                       "problems": problems, "declared_not_defined": missing,
                       "dynamic_bounded_frames": sorted(bounded)}
        failures += [f"{t}: stack: {p}" for p in sorted(set(problems))]
        summary.append((t, wf, res[wf]["bytes"] if wf else 0, budget, "OK" if not problems else "FAIL"))
    md += ["| target | worst public function | bytes | budget | status |", "| --- | --- | ---: | ---: | --- |"]
    md += [f"| {t} | {f} | {b} | {bu} | {s} |" for t, f, b, bu, s in summary]
    st = [t for t in targets if "stack" in rep["targets"].get(t, {})]
    if st:
        md += ["", "worst case per public function [bytes] (ffcore frames; external leaves - libm, memset/memcpy, libgcc helpers - not included):", "",
               "| function | " + " | ".join(st) + " |", "| --- |" + " ---: |" * len(st)]
        fns = sorted({f for t in st for f in rep["targets"][t]["stack"]["functions"]},
                     key=lambda f: -rep["targets"][st[-1]]["stack"]["functions"].get(f, {"bytes": 0})["bytes"])
        for f in fns:
            md.append(f"| {f} | " + " | ".join(str(rep["targets"][t]["stack"]["functions"].get(f, {}).get("bytes", "-")) for t in st) + " |")
        last = rep["targets"][st[-1]]["stack"]
        wf = max(last["functions"], key=lambda f: last["functions"][f]["bytes"])
        md += ["", f"deepest chain on {st[-1]}: " + " -> ".join(last["functions"][wf]["path"]),
               "", "external leaves called: " + ", ".join(last["external_leaves"])]
        for t in st:
            if rep["targets"][t]["stack"]["dynamic_bounded_frames"]:
                md += ["", f"{t}: frames qualified dynamic,bounded (GCC: the dynamic part is bounded at compile time and the figure is its upper bound; used above): "
                       + ", ".join(rep["targets"][t]["stack"]["dynamic_bounded_frames"])]
        nd = sorted({f for t in st for f in rep["targets"][t]["stack"]["declared_not_defined"]})
        if nd:
            md += ["", "declared in c/include but not defined in the library: " + ", ".join(nd)]
    md.append("")

# ---------------------------------------------------------------- deps
if "deps" in checks:
    md += ["## 3. Dependencies (undefined symbols of libffcore.a; scripts/check_symbols.sh with the target's nm)", "",
           "| target | status | external references |", "| --- | --- | --- |"]
    for t in targets:
        d = f"{out}/{t}"
        if os.path.exists(f"{d}/build_failed"):
            continue
        txt = rd(f"{d}/deps.txt")
        rc = rd(f"{d}/deps.rc").strip()
        ext = re.search(r"external references:(.*)", txt)
        ext = ext.group(1).split() if ext else []
        ok = rc == "0"
        bad = re.findall(r"FORBIDDEN.*", txt)
        rep["targets"].setdefault(t, {})["deps"] = {"ok": ok, "external": ext, "forbidden": bad}
        if not ok:
            failures.append(f"{t}: deps: " + "; ".join(bad or ["check_symbols failed"]))
        md.append(f"| {t} | {'OK' if ok else 'FAIL: ' + '; '.join(bad)} | {' '.join(ext)} |")
    md.append("")

# ---------------------------------------------------------------- misra
if "misra" in checks:
    m = f"{out}/misra"
    md += ["## 4. MISRA C:2012 (cppcheck misra addon), cppcheck warnings, clang-tidy", ""]
    doc = rd("docs/misra-deviations.md")
    blk = re.search(r"```deviations\n(.*?)```", doc, re.S)
    devs = []
    for line in (blk.group(1).splitlines() if blk else []):
        p = line.split()
        if len(p) >= 3 and not line.startswith("#"):
            devs.append({"id": p[0], "glob": p[1], "max": None if p[2] == "*" else int(p[2]),
                         "pending": len(p) > 3 and p[3] == "pending", "used": 0})
    findings = []
    for line in rd(f"{m}/cppcheck.txt").splitlines():
        p = line.split(":", 4)
        if len(p) == 5 and p[1].isdigit():
            f = os.path.relpath(p[0], root) if os.path.isabs(p[0]) else p[0]
            if p[3] in ("checkersReport", "missingIncludeSystem"):
                continue
            f = re.sub(r"^.*/generated/include/", "<generated>/", f)
            findings.append({"file": f, "line": int(p[1]), "severity": p[2], "id": p[3], "msg": p[4]})
    if not rd(f"{m}/cppcheck.version"):
        failures.append("misra: cppcheck not run")
    remaining, deviated, pending = [], [], []
    for fd in findings:
        dv = next((d for d in devs if d["id"] == fd["id"] and fnmatch.fnmatch(fd["file"], d["glob"])), None)
        if dv is None:
            remaining.append(fd)
        else:
            dv["used"] += 1
            (pending if dv["pending"] else deviated).append(fd)
    for d in devs:
        if d["max"] is not None and d["used"] > d["max"]:
            failures.append(f"misra: {d['id']} in {d['glob']}: {d['used']} findings, deviation allows {d['max']}")
    failures += [f"misra: {x['file']}:{x['line']}: {x['id']} {x['msg']}" for x in remaining]
    per = collections.OrderedDict()
    for fd in sorted(findings, key=lambda x: x["id"]):
        r = per.setdefault(fd["id"], {"found": 0, "deviated": 0, "pending": 0, "remaining": 0})
        r["found"] += 1
    for lst, key in ((deviated, "deviated"), (pending, "pending"), (remaining, "remaining")):
        for fd in lst:
            per[fd["id"]][key] += 1
    rep["misra"] = {"cppcheck": rd(f"{m}/cppcheck.version").strip(), "per_rule": per,
                    "remaining": remaining, "pending": pending,
                    "deviations": [{k: v for k, v in d.items()} for d in devs]}
    md += [f"{rd(f'{m}/cppcheck.version').strip()}, `--addon=misra --enable=warning,style,portability,performance`, "
           f"{len(findings)} findings: {len(deviated)} under documented deviations (docs/misra-deviations.md), "
           f"{len(pending)} pending (files being edited), {len(remaining)} remaining.", "",
           "| rule / check | found | deviated | pending | remaining |", "| --- | ---: | ---: | ---: | ---: |"]
    md += [f"| {k} | {v['found']} | {v['deviated']} | {v['pending']} | {v['remaining']} |" for k, v in per.items()]
    if remaining:
        md += ["", "remaining findings:", ""] + [f"* {x['file']}:{x['line']}: {x['id']}: {x['msg']}" for x in remaining]
    tidy = rd(f"{m}/clang-tidy.txt")
    tw = re.findall(r"^(\S+?):(\d+):\d+: (?:warning|error): (.*) \[([^\]]+)\]$", tidy, re.M)
    if not rd(f"{m}/clang-tidy.version"):
        failures.append("misra: clang-tidy not run")
    tcount = collections.Counter(x[3] for x in tw)
    rep["clang_tidy"] = {"version": rd(f"{m}/clang-tidy.version").strip(), "checks": rd(f"{m}/clang-tidy.checks").strip(),
                         "per_check": dict(tcount), "findings": [{"file": os.path.relpath(a, root), "line": int(b), "msg": c, "check": e} for a, b, c, e in tw]}
    failures += [f"clang-tidy: {os.path.relpath(a, root)}:{b}: {c} [{e}]" for a, b, c, e in tw]
    md += ["", f"clang-tidy {rep['clang_tidy']['version']} `{rep['clang_tidy']['checks']}`: {len(tw)} findings"
           + ("" if not tw else ": " + ", ".join(f"{k} {v}" for k, v in tcount.items())), ""]

# ---------------------------------------------------------------- precision
if "precision" in checks:
    p = f"{out}/precision"
    md += ["## 5. Precision: FF_REAL=float against the double host run", ""]
    ref_t = rd(f"{p}/host-double.txt")
    pres = {}
    if not ref_t:
        failures.append("precision: no double host dump")
    runs = [("host (x86-64, float)", "host-float.txt"), ("Cortex-M4F (fpv4-sp-d16, float)", "cortex-m4f-float.txt")]
    for label, fn in runs:
        txt = rd(f"{p}/{fn}")
        if not txt or not ref_t:
            failures.append(f"precision: {label}: no dump")
            continue
        hf, hs, _, _ = compare_dump.parse(ref_t, "double")
        tf, _, tfails, tend = compare_dump.parse(txt, label)
        if tfails or tend is None or tend[1] != 0:
            failures.append(f"precision: {label}: failed calls {tfails} / end {tend}")
        tv = dict(tf)
        gmax = collections.defaultdict(float)
        for n, v in hf:
            gmax[compare_dump.group_of(n)] = max(gmax[compare_dump.group_of(n)], abs(v))
        worst = collections.OrderedDict()
        for n, v in hf:
            g = compare_dump.group_of(n)
            ref = max(abs(v), hs.get(g, 0.0)) if g == n else max(gmax[g], hs.get(g, 0.0))
            if n not in tv:
                failures.append(f"precision: {label}: {n} missing")
                continue
            e = abs(tv[n] - v) / ref if ref > 0 else abs(tv[n] - v)
            key = re.sub(r"\[\d+\]$", "", n)
            key = re.sub(r"thrust_rsw_mps2\[\d+\]", "thrust_rsw_mps2 (9 samples)", key)
            key = re.sub(r"\.e\d\.M\d$|\.t\d$", "", key)
            if key not in worst or e > worst[key]:
                worst[key] = e
            if not math.isfinite(tv[n]):
                failures.append(f"precision: {label}: {n} not finite")
        pres[label] = worst
    ms = rd(f"{p}/cortex-m4f-float.ms").strip()
    rep["precision"] = {"max_relative_error": pres, "cortex_m4f_float_run_ms": ms}
    if pres:
        labels = list(pres)
        keys = list(next(iter(pres.values())).keys())
        md += ["largest relative error per figure group (scalars: relative; vector components: normwise, "
               "against the vector's largest double component; final errors: against the target state's size):", "",
               "| figure | " + " | ".join(labels) + " |", "| --- |" + " ---: |" * len(labels)]
        for k in keys:
            md.append(f"| {k} | " + " | ".join(f"{pres[lb].get(k, float('nan')):.2e}" for lb in labels) + " |")
        md += ["", f"Cortex-M4F float image: qemu-system-arm run {ms} ms (wall clock, emulated)", ""]

status = "PASS" if not failures else "FAIL"
head = [f"# ffcore flight evidence report", "",
        f"checks: {', '.join(checks)}; targets: {', '.join(targets)}; {os.environ['FF_REPORT_SECONDS']} s of builds and tool runs.",
        f"**Result: {status}**" + ("" if not failures else f" ({len(failures)} failures, listed at the end)"), ""]
tail = ["## Failures", ""] + [f"* {f}" for f in failures] if failures else []
text = "\n".join(head + md + tail) + "\n"
rep["status"] = status
with open(f"{out}/report.md", "w", encoding="utf-8") as f:
    f.write(text)
with open(f"{out}/report.json", "w", encoding="utf-8") as f:
    json.dump(rep, f, indent=1, sort_keys=False)
    f.write("\n")
sys.stdout.write(text)
sys.exit(0 if not failures else 1)
PYEOF
rc=$?
log "report: $out/report.md, $out/report.json (exit $rc)"
exit "$rc"
