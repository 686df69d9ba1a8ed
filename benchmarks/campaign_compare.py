"""Compare two campaign tables row by row on the (run, sc_index) pairs they share.

Usage: .venv/bin/python benchmarks/campaign_compare.py DIR_A DIR_B
(each a campaign output folder with runs.parquet). Prints how many shared rows there are and
how many fields differ (NaN equal to NaN); exit status 1 if any differs. Used for the check in
docs/campaign.md that the first 1000 runs of the 10,000-run campaign equal the 1000-run one.
"""
import sys
from pathlib import Path

import pyarrow.parquet as pq


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    a = {(r["run"], r["sc_index"]): r for r in pq.read_table(Path(argv[1]) / "runs.parquet").to_pylist()}
    b = pq.read_table(Path(argv[2]) / "runs.parquet").to_pylist()
    shared = [r for r in b if (r["run"], r["sc_index"]) in a]
    diffs = {}
    for r in shared:
        x = a[(r["run"], r["sc_index"])]
        for c, v in r.items():
            w = x.get(c)
            if v != w and not (v != v and w != w):
                diffs[c] = diffs.get(c, 0) + 1
    print("%d shared rows, %d columns, %d differing fields %s"
          % (len(shared), len(b[0]) if b else 0, sum(diffs.values()), diffs or ""))
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
