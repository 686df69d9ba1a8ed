"""The Python exception class of every C status (pure Python: no extension needed).

One row per ``FfStatus`` of ``c/include/ffcore/ff_types.h`` other than FF_OK: the C name, the
Python class name and its docstring. :mod:`ffcore._errors` builds the classes from these rows
and refuses to import when they and the compiled library's ``ff_status_name`` list differ (a C
status without a row, or a row for a status the library no longer has). ``ffcore/__init__.py``
reads the class names from here, so the package can name them without loading the extension.
"""
from typing import Tuple

#: (C status name, Python class name, docstring), any order (the classes follow the C enum).
STATUS_CLASSES: Tuple[Tuple[str, str, str], ...] = (
    ("FF_ERR_NULL_POINTER", "NullPointerError",
     "FF_ERR_NULL_POINTER: a required pointer was NULL (a binding bug if seen from Python)."),
    ("FF_ERR_NOT_FINITE", "NotFiniteError",
     "FF_ERR_NOT_FINITE: a real argument or array element was NaN or +-Inf."),
    ("FF_ERR_SMA_RANGE", "SemiMajorAxisRangeError", "FF_ERR_SMA_RANGE: semi-major axis a <= 0."),
    ("FF_ERR_ECC_RANGE", "EccentricityRangeError", "FF_ERR_ECC_RANGE: eccentricity e < 0 or e >= 1."),
    ("FF_ERR_MU_RANGE", "GravParameterRangeError", "FF_ERR_MU_RANGE: gravitational parameter mu <= 0."),
    ("FF_ERR_ANGLE_ORDER", "AngleOrderError",
     "FF_ERR_ANGLE_ORDER: final true anomaly not greater than the initial one."),
    ("FF_ERR_SPAN_RANGE", "SpanRangeError", "FF_ERR_SPAN_RANGE: manoeuvre longer than MAX_SPAN_REV revolutions."),
    ("FF_ERR_NODES_RANGE", "NodesRangeError",
     "FF_ERR_NODES_RANGE: node count not a multiple of GL_ORDER in [GL_ORDER, MAX_NODES]."),
    ("FF_ERR_DIM_RANGE", "DimensionRangeError", "FF_ERR_DIM_RANGE: matrix dimension outside [1, MAX_SOLVE_DIM]."),
    ("FF_ERR_SINGULAR", "SingularMatrixError",
     "FF_ERR_SINGULAR: a pivot fell below PIVOT_REL_TOL times the largest entry."),
    ("FF_ERR_ILL_CONDITIONED", "IllConditionedError",
     "FF_ERR_ILL_CONDITIONED: condition estimate above COND_MAX.\n\n"
     "    ``cond_estimate`` holds the estimate when the raising function has it, else None.\n    "),
    ("FF_ERR_NO_CONVERGENCE", "NoConvergenceError",
     "FF_ERR_NO_CONVERGENCE: a bounded iteration (Kepler solver) did not converge."),
    ("FF_ERR_THRUST_LIMITS", "ThrustLimitsError", "FF_ERR_THRUST_LIMITS: thrust limits negative or u_min > u_max."),
    ("FF_ERR_NOT_INITIALISED", "NotInitialisedError",
     "FF_ERR_NOT_INITIALISED: an orbit or plan used before successful initialisation."),
    ("FF_ERR_OUT_OF_RANGE", "OutOfRangeError",
     "FF_ERR_OUT_OF_RANGE: evaluation point outside the valid interval (or |angle| too large)."),
    ("FF_ERR_BAD_MODE", "BadModeError", "FF_ERR_BAD_MODE: an enumerated argument is not one of its values."),
    ("FF_ERR_SPACECRAFT_RANGE", "SpacecraftRangeError",
     "FF_ERR_SPACECRAFT_RANGE: spacecraft count outside [1, MAX_SPACECRAFT]."),
    ("FF_ERR_STEPS_RANGE", "StepsRangeError", "FF_ERR_STEPS_RANGE: step count outside [PMP_MIN_STEPS, MAX_STEPS]."),
    ("FF_ERR_MASS_RANGE", "MassRangeError", "FF_ERR_MASS_RANGE: a spacecraft mass is not > 0."),
    ("FF_ERR_BUFFER_SIZE", "BufferSizeError",
     "FF_ERR_BUFFER_SIZE: a caller buffer is smaller than the output it must hold\n"
     "    (a binding bug if seen from the typed layer, which sizes every buffer)."),
    ("FF_ERR_RHO_MIN_RANGE", "RhoMinRangeError",
     "FF_ERR_RHO_MIN_RANGE: collision-avoidance distance rho_min not > 0."),
    ("FF_ERR_WEIGHT_RANGE", "WeightRangeError",
     "FF_ERR_WEIGHT_RANGE: avoidance weight delta0 < 0 (or not > 0 where a start weight is needed)."),
    ("FF_ERR_RELAXATION_RANGE", "RelaxationRangeError",
     "FF_ERR_RELAXATION_RANGE: relaxation factor of the damped update outside (0, 1]."),
    ("FF_ERR_ITERATIONS_RANGE", "IterationsRangeError",
     "FF_ERR_ITERATIONS_RANGE: iteration bound outside [1, FF_PMP_AVOID_MAX_ITER]."),
    ("FF_ERR_TOLERANCE_RANGE", "ToleranceRangeError", "FF_ERR_TOLERANCE_RANGE: convergence tolerance not > 0."),
    ("FF_ERR_CONTINUATION_RANGE", "ContinuationRangeError",
     "FF_ERR_CONTINUATION_RANGE: automatic-weight continuation growth <= 1 or fraction outside (0, 1]."),
    ("FF_ERR_SCHEDULE_RANGE", "ScheduleRangeError",
     "FF_ERR_SCHEDULE_RANGE: guidance replan schedule or window invalid."),
)

#: The Python class names, in the rows' order.
CLASS_NAMES: Tuple[str, ...] = tuple(row[1] for row in STATUS_CLASSES)
