"""Which dispersion sets the gto campaign's final velocity error (docs/campaign.md, "The
navigation-error default"): final errors of chosen runs of the gto campaign with the dispersions
changed case by case, every other one at its default unless the case starts from none.

    .venv/bin/python benchmarks/campaign_dispersion_study.py            # runs 0-3, every case
    .venv/bin/python benchmarks/campaign_dispersion_study.py --runs 0,1 --cases defaults dt2

Each case is `campaign.run_one` of `CampaignSpec(gto, dispersions, seed=0, dt)`, so a run's draws
are those of the campaign's row of the same index. Prints one table row per case: final velocity
error min-max (median) over the spacecraft of the runs [mm/s], spacecraft and runs above 0.05 mm/s,
final position error min-max [mm].
"""
import argparse
import dataclasses

import numpy as np

from ffcore import campaign as cp

#: name: (label, start from Dispersions.none()?, overrides, truth step [s])
CASES = {
    "none": ("nothing dispersed", True, {}, 10.0),
    "no_nav_no_thrust": ("all but navigation and thrusters", False,
                         dict(navigation_position_sigma=0.0, navigation_velocity_sigma=0.0,
                              thrust_scale_sigma=0.0, thrust_misalignment_sigma_deg=0.0), 10.0),
    "thrust_alone": ("thruster scale 1 % + misalignment 0.5 deg alone", True,
                     dict(thrust_scale_sigma=0.01, thrust_misalignment_sigma_deg=0.5), 10.0),
    "no_thrust": ("all but the thrusters (navigation 1 mm, 1 um/s)", False,
                  dict(thrust_scale_sigma=0.0, thrust_misalignment_sigma_deg=0.0), 10.0),
    "nav0": ("all, navigation 0", False, dict(navigation_position_sigma=0.0, navigation_velocity_sigma=0.0), 10.0),
    "nav_fine": ("all, navigation 0.1 mm, 0.1 um/s", False,
                 dict(navigation_position_sigma=1e-4, navigation_velocity_sigma=1e-7), 10.0),
    "defaults": ("all (defaults)", False, {}, 10.0),
    "nav_coarse": ("all, navigation 1 cm, 10 um/s", False,
                   dict(navigation_position_sigma=1e-2, navigation_velocity_sigma=1e-5), 10.0),
    "dt2": ("all (defaults), truth step 2 s", False, {}, 2.0),
}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", default="0,1,2,3", help="run indices (comma-separated)")
    ap.add_argument("--cases", nargs="*", default=list(CASES), choices=list(CASES))
    args = ap.parse_args()
    runs = [int(x) for x in args.runs.split(",")]
    sc, disp = cp.load_campaign("gto")
    print("| dispersions | final velocity error [mm/s] min-max (median) | spacecraft > 0.05 mm/s "
          "| runs missing 0.05 mm/s | final position error [mm] |")
    for name in args.cases:
        label, from_none, overrides, dt = CASES[name]
        d = dataclasses.replace(cp.Dispersions.none() if from_none else disp, **overrides)
        spec = cp.CampaignSpec(sc, d, seed=0, dt=dt)
        vel, pos, missed = [], [], 0
        for k in runs:
            rows = cp.run_one(spec, k)["rows"]
            v = [1e3 * r["final_velocity_error"] for r in rows]
            vel += v
            pos += [1e3 * r["final_position_error"] for r in rows]
            missed += any(x > 0.05 for x in v)
        print("| %s | %.3f-%.3f (%.3f) | %d/%d | %d/%d | %.2f-%.2f |" % (
            label, min(vel), max(vel), float(np.median(vel)), sum(x > 0.05 for x in vel), len(vel),
            missed, len(runs), min(pos), max(pos)), flush=True)


if __name__ == "__main__":
    main()
