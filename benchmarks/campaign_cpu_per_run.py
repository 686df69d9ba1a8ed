"""CPU seconds per gto campaign run in this process (docs/campaign.md, "the load-insensitive
figure"): `campaign.run_one` of the gto campaign (seed 0, dt 10 s, default dispersions) for the
given runs after one warm-up run, with the truth and guidance wall time per run.

    .venv/bin/python benchmarks/campaign_cpu_per_run.py 0,1,2,3
"""
import sys
import time

from ffcore import campaign as cp


def main() -> None:
    runs = [int(x) for x in (sys.argv[1] if len(sys.argv) > 1 else "0,1,2,3").split(",")]
    sc, disp = cp.load_campaign("gto")
    spec = cp.CampaignSpec(sc, disp, seed=0, dt=10.0)
    cp.run_one(spec, 99)  # warm-up (imports, Earth orientation data)
    cpu, truth_s, guidance_s = [], [], []
    for k in runs:
        c0 = time.process_time()
        probe: dict = {}
        cp.run_one(spec, k, probe)
        cpu.append(time.process_time() - c0)
        truth_s.append(probe["truth_s"])
        guidance_s.append(probe["guidance_s"])
    print("CPU s per run %s, mean %.3f; truth wall %.3f s, guidance wall %.3f s per run" % (
        " ".join("%.2f" % c for c in cpu), sum(cpu) / len(cpu), sum(truth_s) / len(truth_s),
        sum(guidance_s) / len(guidance_s)))


if __name__ == "__main__":
    main()
