"""CFFI builder of ``ffcore._ffcore_cffi`` (API mode, out-of-line).

This file is the ONE place where the C API is declared to Python (the cdef).
The declarations follow ``c/include/ffcore/*.h`` but leave every value the
compiler knows to the compiler: enum values, integer constants (``#define X
...``), real constants (``static const double X;``), array lengths (``[...]``)
and struct layouts (``...;``), so the binding cannot drift from the headers.
The ``FfStatus`` enumerators are read from ``ff_types.h`` itself
(:func:`status_enumerators`), not copied here.

The extension compiles the C sources ``c/src/*.c`` itself (no separately
installed library). ``ff_config.h`` is generated here from
``c/include/ffcore/ff_config.h.in`` with the defaults of the
``set(FF_... "N" CACHE STRING ...)`` lines of the top-level ``CMakeLists.txt``
(the single source of truth for the configuration), into the build-private,
git-ignored directory ``python/ffcore/_generated/include``.

Used by ``setup.py`` (``cffi_modules``); ``python python/ffcore/_build_ffi.py``
builds the extension in place for development (``setup.py build_ext --inplace``).
"""

import glob
import os
import re

from cffi import FFI

_HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(_HERE))
C_INCLUDE = os.path.join(ROOT, "c", "include")
C_SRC = os.path.join(ROOT, "c", "src")
GENERATED_INCLUDE = os.path.join(_HERE, "_generated", "include")

# Option -> value substituted into ff_config.h.in. FF_REAL is the only string
# option; it becomes FF_REAL_IS_FLOAT (as in CMakeLists.txt).
_CACHE_RE = re.compile(r'^\s*set\(\s*(FF_[A-Z0-9_]+)\s+"([^"]*)"\s+CACHE\s+STRING\b', re.M)
_INT_OPTIONS = ("FF_MAX_SOLVE_DIM", "FF_MAX_NODES", "FF_DEFAULT_NODES", "FF_MAX_SPAN_REV",
                "FF_MAX_SPACECRAFT", "FF_MAX_STEPS")


def cmake_defaults(cmakelists=os.path.join(ROOT, "CMakeLists.txt")):
    """Return {name: value} for the ``set(FF_X "v" CACHE STRING ...)`` lines of CMakeLists.txt.

    Raises RuntimeError when an expected option is missing or malformed, with
    the same rules as the CMake configure step (positive integers,
    FF_DEFAULT_NODES <= FF_MAX_NODES, FF_MAX_SOLVE_DIM >= 6, FF_REAL double|float).
    """
    with open(cmakelists, encoding="utf-8") as handle:
        text = handle.read()
    found = dict(_CACHE_RE.findall(text))
    missing = [name for name in ("FF_REAL",) + _INT_OPTIONS if name not in found]
    if missing:
        raise RuntimeError("CMakeLists.txt lacks CACHE STRING defaults for " + ", ".join(missing))
    values = {}
    if found["FF_REAL"] == "double":
        values["FF_REAL_IS_FLOAT"] = "0"
    elif found["FF_REAL"] == "float":
        values["FF_REAL_IS_FLOAT"] = "1"
    else:
        raise RuntimeError("FF_REAL must be 'double' or 'float', got %r" % found["FF_REAL"])
    for name in _INT_OPTIONS:
        if not re.fullmatch(r"[1-9][0-9]*", found[name]):
            raise RuntimeError("%s must be a positive integer, got %r" % (name, found[name]))
        values[name] = found[name]
    if int(values["FF_DEFAULT_NODES"]) > int(values["FF_MAX_NODES"]):
        raise RuntimeError("FF_DEFAULT_NODES exceeds FF_MAX_NODES")
    if int(values["FF_MAX_SOLVE_DIM"]) < 6:
        raise RuntimeError("FF_MAX_SOLVE_DIM must be at least 6")
    return values


def write_config_header(out_dir=GENERATED_INCLUDE):
    """Generate ``<out_dir>/ffcore/ff_config.h`` from ff_config.h.in (like CMake's @ONLY).

    The output has no timestamp and is rewritten only when its content changes.
    Returns the option values used.
    """
    values = cmake_defaults()
    template_path = os.path.join(C_INCLUDE, "ffcore", "ff_config.h.in")
    with open(template_path, encoding="utf-8") as handle:
        text = handle.read()

    def substitute(match):
        name = match.group(1)
        if name not in values:
            raise RuntimeError("ff_config.h.in uses @%s@, which has no default in CMakeLists.txt" % name)
        return values[name]

    text = re.sub(r"@([A-Za-z0-9_]+)@", substitute, text)
    target_dir = os.path.join(out_dir, "ffcore")
    os.makedirs(target_dir, exist_ok=True)
    target = os.path.join(target_dir, "ff_config.h")
    old = None
    if os.path.exists(target):
        with open(target, encoding="utf-8") as handle:
            old = handle.read()
    if old != text:
        with open(target, "w", encoding="utf-8") as handle:
            handle.write(text)
    return values


CDEF = r"""
/* ff_config.h */
#define FF_REAL_IS_FLOAT ...
#define FF_MAX_SOLVE_DIM ...
#define FF_MAX_NODES ...
#define FF_DEFAULT_NODES ...
#define FF_MAX_SPAN_REV ...
#define FF_MAX_SPACECRAFT ...
#define FF_MAX_STEPS ...

/* ff_types.h (the FfStatus enumerators are filled in by full_cdef()) */
typedef float... ff_real;
typedef enum {
@FF_STATUS_ENUMERATORS@
    ...
} FfStatus;
FfStatus ff_status_message(FfStatus status, const char **message);
FfStatus ff_status_name(FfStatus status, const char **name);

/* ff_orbit.h */
static const double FF_MU_EARTH_M3S2;
static const double FF_MAX_ABS_ANGLE_RAD;
static const double FF_KEPLER_TOL_RAD;
#define FF_KEPLER_MAX_ITER ...
#define FF_ORBIT_VALID_MARKER ...
typedef struct {
    ff_real sma_m;
    ff_real ecc;
    ff_real mu_m3s2;
    ff_real n_rad_s;
    ff_real p_m;
    ff_real h_m2_s;
    ff_real gamma_s05;
    ff_real eta;
    unsigned int valid_marker;
    ...;
} FfOrbit;
FfStatus ff_orbit_init(FfOrbit *orbit, ff_real sma_m, ff_real ecc, ff_real mu_m3s2);
FfStatus ff_orbit_check(const FfOrbit *orbit);
FfStatus ff_true_to_eccentric(ff_real ecc, ff_real theta_rad, ff_real *ecc_anom_rad);
FfStatus ff_eccentric_to_true(ff_real ecc, ff_real ecc_anom_rad, ff_real *theta_rad);
FfStatus ff_eccentric_to_mean(ff_real ecc, ff_real ecc_anom_rad, ff_real *mean_anom_rad);
FfStatus ff_mean_to_eccentric(ff_real ecc, ff_real mean_anom_rad, ff_real *ecc_anom_rad,
                              int *iterations);
FfStatus ff_true_to_mean(ff_real ecc, ff_real theta_rad, ff_real *mean_anom_rad);
FfStatus ff_mean_to_true(ff_real ecc, ff_real mean_anom_rad, ff_real *theta_rad);
FfStatus ff_time_to_true(const FfOrbit *orbit, ff_real t_s, ff_real *theta_rad);
FfStatus ff_true_to_time(const FfOrbit *orbit, ff_real theta_rad, ff_real *t_s);
FfStatus ff_true_anomaly_rate(const FfOrbit *orbit, ff_real theta_rad, ff_real *theta_dot_rad_s);

/* ff_th.h */
#define FF_STATE_DIM ...
#define FF_MAT6_LEN ...
#define FF_GL_ORDER ...
FfStatus ff_th_phi(const FfOrbit *orbit, ff_real theta_rad, ff_real theta0_rad, ff_real *phi);
FfStatus ff_th_psi(const FfOrbit *orbit, ff_real theta_rad, ff_real theta0_rad, ff_real *psi);
FfStatus ff_th_c(ff_real ecc, ff_real *c);
FfStatus ff_th_c_inv(ff_real ecc, ff_real *c_inv);
FfStatus ff_th_phi_inv(const FfOrbit *orbit, ff_real theta_rad, ff_real theta0_rad,
                       ff_real *phi_inv);
FfStatus ff_th_stm(const FfOrbit *orbit, ff_real theta_rad, ff_real theta0_rad, ff_real *stm);
FfStatus ff_th_physical_to_pseudo(const FfOrbit *orbit, ff_real theta_rad,
                                  const ff_real *state_rsw, ff_real *pseudo);
FfStatus ff_th_pseudo_to_physical(const FfOrbit *orbit, ff_real theta_rad,
                                  const ff_real *pseudo, ff_real *state_rsw);
FfStatus ff_th_s_matrix(const FfOrbit *orbit, ff_real theta0_rad, ff_real theta_rad,
                        int nodes, ff_real *s);

/* ff_linsolve.h */
static const double FF_PIVOT_REL_TOL;
static const double FF_COND_MAX;
typedef struct { ...; } FfLinsolveWork;
FfStatus ff_linsolve(int n, const ff_real *a, const ff_real *b, ff_real *x,
                     ff_real *cond_estimate, FfLinsolveWork *work);

/* ff_eo.h */
#define FF_EO_PLAN_VALID_MARKER ...
static const double FF_EO_MIN_SPAN_RAD;
static const double FF_EO_MAX_ECC;
static const double FF_EO_COND_MAX;
static const double FF_EO_MISS_REL;
static const double FF_EO_MISS_COND_FACTOR;
typedef struct {
    FfOrbit orbit;
    ff_real theta0_rad;
    ff_real thetaf_rad;
    int nodes;
    ff_real xi0_rsw[...];
    ff_real xif_rsw[...];
    ff_real k[...];
    ff_real s_f[...];
    ff_real lambda0[...];
    ff_real a0[...];
    ff_real cost_j;
    ff_real cond_estimate;
    ff_real miss_rel;
    unsigned int valid_marker;
    ...;
} FfEoPlan;
typedef struct { ...; } FfEoWork;
FfStatus ff_eo_plan(const FfOrbit *orbit, ff_real theta0_rad, ff_real thetaf_rad,
                    const ff_real *xi0_rsw, const ff_real *xif_rsw,
                    int nodes, FfEoPlan *plan, FfEoWork *work);
FfStatus ff_eo_thrust(const FfEoPlan *plan, ff_real theta_rad, ff_real *thrust_rsw);
FfStatus ff_eo_state(const FfEoPlan *plan, ff_real theta_rad, ff_real *state_rsw);
FfStatus ff_eo_delta_v(const FfEoPlan *plan, int nodes, ff_real *delta_v_m_s);

/* ff_clamp.h */
typedef enum {
    FF_CLAMP_PER_AXIS,
    FF_CLAMP_NORM,
    ...
} FfClampMode;
FfStatus ff_clamp_thrust(FfClampMode mode, const ff_real *u_in, ff_real u_min, ff_real u_max,
                         ff_real *u_out, int *clamped);

/* ff_lvlh.h (frame LVLH_D = the GTO paper's; _dt / _dth velocities) */
#define FF_LVLHD_X ...
#define FF_LVLHD_XP ...
#define FF_LVLHD_Z ...
#define FF_LVLHD_ZP ...
#define FF_LVLHD_Y ...
#define FF_LVLHD_YP ...
#define FF_LVLH_XZ_DIM ...
#define FF_LVLH_Y_DIM ...
#define FF_MAT4_LEN ...
#define FF_MAT2_LEN ...
FfStatus ff_lvlh_input_scale(const FfOrbit *orbit, ff_real theta_rad, ff_real *scale_s2);
FfStatus ff_lvlh_a_blocks(ff_real ecc, ff_real theta_rad, ff_real *a_xz, ff_real *a_y);
FfStatus ff_lvlh_a_matrix(ff_real ecc, ff_real theta_rad, ff_real *a);
FfStatus ff_lvlh_stm(const FfOrbit *orbit, ff_real theta_rad, ff_real theta0_rad, ff_real *stm);
FfStatus ff_lvlh_vec_from_rsw(const ff_real *v_rsw, ff_real *v_lvlhd_xyz);
FfStatus ff_lvlh_vec_to_rsw(const ff_real *v_lvlhd_xyz, ff_real *v_rsw);
FfStatus ff_lvlh_state_from_rsw_dt(const FfOrbit *orbit, ff_real theta_rad,
                                   const ff_real *state_rsw_dt, ff_real *state_lvlhd_dth);
FfStatus ff_lvlh_state_to_rsw_dt(const FfOrbit *orbit, ff_real theta_rad,
                                 const ff_real *state_lvlhd_dth, ff_real *state_rsw_dt);
FfStatus ff_lvlh_state_dt_to_dth(const FfOrbit *orbit, ff_real theta_rad,
                                 const ff_real *state_lvlhd_dt, ff_real *state_lvlhd_dth);
FfStatus ff_lvlh_state_dth_to_dt(const FfOrbit *orbit, ff_real theta_rad,
                                 const ff_real *state_lvlhd_dth, ff_real *state_lvlhd_dt);

/* ff_pontryagin.h */
#define FF_PMP_MIN_STEPS ...
static const double FF_PMP_MIN_MASS_KG;
#define FF_PMP_DEFAULT_STEPS ...
#define FF_PMP_GL_NODES ...
#define FF_PMP_TRAJ_MAX_LEN ...
#define FF_PMP_CONTROL_MAX_LEN ...
#define FF_PMP_PLAN_VALID_MARKER ...
typedef enum {
    FF_PMP_EXACT,
    FF_PMP_EULER,
    ...
} FfPmpDiscretization;
typedef struct {
    int num_spacecraft;
    int steps;
    FfPmpDiscretization discretization;
    ff_real theta1_rad;
    ff_real theta2_rad;
    ff_real initial_lvlhd_dth[...];
    ff_real target_lvlhd_dth[...];
    ff_real mass_kg[...];
    ff_real u_min_n;
    ff_real u_max_n;
    ...;
} FfPmpProblem;
typedef struct {
    ff_real *traj_lvlhd_dth;
    int traj_capacity;
    ff_real *u_lvlhd_mps2;
    int u_capacity;
    ff_real *u_clamped_lvlhd_mps2;
    int u_clamped_capacity;
    ...;
} FfPmpOutputs;
typedef struct {
    int num_spacecraft;
    int steps;
    FfPmpDiscretization discretization;
    ff_real theta1_rad;
    ff_real theta2_rad;
    ff_real dtheta_rad;
    ff_real lambda0[...];
    ff_real cost_energy;
    ff_real miss_pos_m;
    ff_real miss_vel_m_rad;
    ff_real cond_xz;
    ff_real cond_y;
    ff_real max_accel_mps2;
    ff_real clamped_fraction;
    int clamped_count;
    unsigned int valid_marker;
    ...;
} FfPmpPlan;
typedef struct { ...; } FfPmpWork;
FfStatus ff_pmp_problem_init(FfPmpProblem *problem);
FfStatus ff_pmp_plan(const FfOrbit *orbit, const FfPmpProblem *problem, FfPmpWork *work,
                     FfPmpPlan *plan, FfPmpOutputs *outputs);

/* ff_pontryagin.h: collision avoidance */
#define FF_PMP_AVOID_MAX_ITER ...
#define FF_PMP_AUTO_MAX_STEPS ...
#define FF_PMP_REF_MAX_LEN ...
typedef enum {
    FF_PMP_AVOID_OFF,
    FF_PMP_AVOID_FIXED,
    FF_PMP_AVOID_AUTO,
    FF_PMP_AVOID_REFERENCE,
    ...
} FfPmpAvoidMode;
typedef struct {
    FfPmpAvoidMode mode;
    ff_real rho_min_m;
    ff_real delta0;
    ff_real relaxation;
    int adapt_relaxation;
    int warm_start;
    int max_iterations;
    ff_real tol_rel;
    ff_real auto_growth;
    ff_real auto_fraction;
    ...;
} FfPmpAvoidance;
typedef struct {
    ff_real ref_pos_lvlhd_m[...];
    ...;
} FfPmpAvoidWork;
typedef struct {
    FfPmpAvoidMode mode;
    int converged;
    int iterations;
    int auto_steps;
    int auto_reached;
    int endpoint_violation;
    ff_real residual_m;
    ff_real relaxation_final;
    ff_real delta0_used;
    ff_real cost_avoidance;
    ff_real closest_m;
    int closest_i;
    int closest_j;
    int closest_step;
    ff_real closest_theta_rad;
    ff_real unprotected_closest_m;
    ...;
} FfPmpAvoidReport;
FfStatus ff_pmp_avoidance_init(FfPmpAvoidance *avoid);
FfStatus ff_pmp_avoidance_unit_weight(const FfOrbit *orbit, ff_real *delta0);
FfStatus ff_pmp_plan_avoid(const FfOrbit *orbit, const FfPmpProblem *problem,
                           const FfPmpAvoidance *avoid, FfPmpWork *work,
                           FfPmpAvoidWork *avoid_work, FfPmpPlan *plan, FfPmpAvoidReport *report,
                           FfPmpOutputs *outputs);
FfStatus ff_pmp_resample_reference(FfPmpAvoidWork *work, int num_spacecraft, ff_real theta_old_rad,
                                   int steps_old, ff_real theta_new_rad, int steps_new,
                                   ff_real theta2_rad);

/* ff_guidance.h */
#define FF_GUIDANCE_MIN_STEPS ...
#define FF_GUIDANCE_VALID_MARKER ...
#define FF_GUIDANCE_CMD_LEN ...
typedef struct {
    ff_real t1_s;
    ff_real t2_s;
    int num_spacecraft;
    int steps;
    FfPmpDiscretization discretization;
    ff_real target_lvlhd_dt[...];
    ff_real mass_kg[...];
    ff_real u_min_n;
    ff_real u_max_n;
    FfPmpAvoidance avoidance;
    ff_real replan_every_s;
    ff_real final_replan_every_s;
    ff_real final_window_s;
    ff_real min_replan_window_s;
    int warm_start;
    ...;
} FfGuidanceConfig;
typedef struct {
    FfGuidanceConfig config;
    FfOrbit orbit;
    ff_real theta1_rad;
    ff_real theta2_rad;
    ff_real dtheta_nominal_rad;
    int have_plan;
    int replans;
    int failed_replans;
    FfStatus last_replan_status;
    int warm_replans;
    int last_replan_warm;
    ff_real plan_t_s;
    ff_real plan_theta_rad;
    ff_real next_replan_s;
    FfPmpProblem problem;
    FfPmpPlan plan;
    FfPmpAvoidReport report;
    unsigned int valid_marker;
    ff_real u_clamped_lvlhd_mps2[...];
    ...;
} FfGuidance;
FfStatus ff_guidance_config_init(FfGuidanceConfig *config);
FfStatus ff_guidance_init(FfGuidance *guidance, const FfOrbit *orbit, const FfGuidanceConfig *config);
FfStatus ff_guidance_replan_lvlhd_dt(FfGuidance *guidance, ff_real t_s, const ff_real *states_lvlhd_dt);
FfStatus ff_guidance_step_lvlhd_dt(FfGuidance *guidance, ff_real t_s, const ff_real *states_lvlhd_dt,
                                   ff_real *cmd_lvlhd_mps2, int *replanned);
FfStatus ff_guidance_command_lvlhd(const FfGuidance *guidance, ff_real t_s, ff_real *cmd_lvlhd_mps2);
FfStatus ff_guidance_next_replan_s(const FfGuidance *guidance, ff_real t_s, ff_real *next_s);
FfStatus ff_guidance_replan_due(int have_plan, ff_real t_s, ff_real next_replan_s, ff_real t2_s,
                                ff_real min_replan_window_s, int *due);
FfStatus ff_guidance_replan_steps(int steps, ff_real theta1_rad, ff_real theta2_rad,
                                  ff_real theta_rad, int *replan_steps);

/* ffcore.h */
#define FFCORE_VERSION_MAJOR ...
#define FFCORE_VERSION_MINOR ...
#define FFCORE_VERSION_PATCH ...
"""

#: The header that declares the FfStatus enum, the one list of status names.
STATUS_HEADER = os.path.join(C_INCLUDE, "ffcore", "ff_types.h")
_STATUS_ENUM_RE = re.compile(r"typedef\s+enum\s*\{(.*?)\}\s*FfStatus\s*;", re.S)
_ENUMERATOR_RE = re.compile(r"(FF_[A-Z0-9_]+)(?:\s*=\s*0)?")


def status_enumerators(header=STATUS_HEADER):
    """The FfStatus enumerators of ff_types.h in declaration order (FF_OK .. FF_STATUS_COUNT).

    The cdef lists them from here rather than from a copy; their values still come from the
    compiler (``...``). RuntimeError if the enum is not found or does not run from FF_OK to
    FF_STATUS_COUNT.
    """
    with open(header, encoding="utf-8") as handle:
        match = _STATUS_ENUM_RE.search(handle.read())
    if match is None:
        raise RuntimeError("%s: typedef enum { ... } FfStatus; not found" % header)
    items = [item.strip() for item in re.sub(r"/\*.*?\*/", "", match.group(1), flags=re.S).split(",")]
    found = [_ENUMERATOR_RE.fullmatch(item) for item in items if item]
    names = [m.group(1) if m else None for m in found]
    if (None in names or len(names) < 2 or names[0] != "FF_OK" or names[-1] != "FF_STATUS_COUNT"
            or any("=" in m.group(0) for m in found[1:])):
        raise RuntimeError("%s: FfStatus must run from FF_OK to FF_STATUS_COUNT, got %r" % (header, names))
    return names


def full_cdef():
    """CDEF with the FfStatus enumerators of ff_types.h filled in."""
    lines = "".join("    %s,\n" % name for name in status_enumerators())
    return CDEF.replace("@FF_STATUS_ENUMERATORS@\n", lines)


# -ffp-contract=off: the same roundings as the CMake builds (CMakeLists.txt, FF_FP_FLAGS).
COMPILE_ARGS = ["-std=c99", "-O2", "-ffp-contract=off"]


def _source_paths(relative=True):
    """c/src/*.c; relative to the project root when building from it (setuptools wants that)."""
    sources = sorted(glob.glob(os.path.join(C_SRC, "*.c")))
    if not sources:
        raise RuntimeError("no C sources found in %s" % C_SRC)
    if relative and os.path.abspath(os.getcwd()) == ROOT:
        sources = [os.path.relpath(path, ROOT) for path in sources]
    return sources


def make_builder(relative_sources=True):
    """Generate ff_config.h and return the configured FFI builder."""
    write_config_header()
    builder = FFI()
    builder.cdef(full_cdef())
    builder.set_source(
        "ffcore._ffcore_cffi",
        '#include "ffcore/ffcore.h"\n',
        sources=_source_paths(relative_sources),
        include_dirs=[GENERATED_INCLUDE, C_INCLUDE, C_SRC],
        extra_compile_args=COMPILE_ARGS,
        libraries=["m"],
    )
    return builder


ffibuilder = make_builder()

if __name__ == "__main__":
    # In-place development build through setup.py, exactly as pip builds the
    # extension (same flags, same abi3 file name next to this file).
    import subprocess
    import sys

    sys.exit(subprocess.call([sys.executable, "setup.py", "-q", "build_ext", "--inplace"], cwd=ROOT))
