"""Monte Carlo campaigns (issue 6): reproducible, dispersions reach the model, nothing lost or
doubled, bad input exits 2 with nothing written, a short campaign with its summary.

A cheap variant of gto keeps this file fast: the same orbit, window, spacecraft, targets and
avoidance, but 300 plan steps, point-mass gravity without third body/SRP/drag (micrometeoroids
kept, so the perturbation seed matters), and 120 s truth steps: ~0.3 s per run instead of
~4-6 s. The mechanism under test (draws, wrappers, dask, tables) does not depend on the fidelity.
"""

import argparse
import dataclasses
import json
import math
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

pytest.importorskip("distributed")
pytest.importorskip("pyarrow")

from ffcore import campaign as cp  # noqa: E402
from ffcore import closedloop, core, scenario, truth  # noqa: E402

DT = 120.0
pytestmark = pytest.mark.skipif(not closedloop.has_c_guidance(), reason="needs the C guidance object")


def cheap_dict(dispersions=None, avoidance=True):
    d = scenario.gto().to_dict()
    d["guidance"]["steps"] = 300
    d["truth"].update(gravity_degree=0, third_body=False, srp=False, drag=False, micrometeoroids=True)
    if not avoidance:
        d["avoidance"] = None
    if dispersions is not None:
        d["dispersions"] = dispersions
    return d


@pytest.fixture(scope="module")
def cheap():
    return scenario.from_dict(cheap_dict())


@pytest.fixture(scope="module")
def spec(cheap):
    return cp.CampaignSpec(cheap, cp.DEFAULT_DISPERSIONS, seed=7, dt=DT)


@pytest.fixture(scope="module")
def cluster2():
    """A 2-worker local cluster shared by several tests through its scheduler address (so the
    --scheduler path is exercised too)."""
    from distributed import LocalCluster

    c = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0")
    yield c
    c.close()


def _rows_equal(a, b):
    assert len(a) == len(b)
    for ra, rb in zip(a, b):
        assert ra.keys() == rb.keys()
        for k in ra:
            x, y = ra[k], rb[k]
            if isinstance(x, float) and math.isnan(x):
                assert isinstance(y, float) and math.isnan(y), k
            else:
                assert x == y, (k, ra["run"], ra["spacecraft"], x, y)


# ----------------------------------------------------------------------------- draws
def test_draws_derive_from_seed_and_index_only(cheap):
    """Run k's draws are SeedSequence(S).spawn(k + 1)[k].spawn(6)[c] for dispersion stream c:
    the same in any order, different for other k or S, and one dispersion switched off leaves
    the others' draws unchanged."""
    D = cp.DEFAULT_DISPERSIONS
    a = [cp.draw(cheap, D, 5, k) for k in range(6)]
    b = [cp.draw(cheap, D, 5, k) for k in reversed(range(6))][::-1]
    for x, y in zip(a, b):
        assert np.array_equal(x.initial_offset, y.initial_offset)
        assert np.array_equal(x.thrust_matrix, y.thrust_matrix) and x.truth_seed == y.truth_seed
    assert not np.array_equal(a[0].initial_offset, a[1].initial_offset)
    assert not np.array_equal(cp.draw(cheap, D, 6, 0).initial_offset, a[0].initial_offset)
    child = np.random.SeedSequence(5).spawn(4)[3].spawn(6)[cp.STREAMS["initial"]]
    assert np.array_equal(np.random.default_rng(child).normal(size=(3, 6)) * np.array([10.0] * 3 + [1e-3] * 3),
                          a[3].initial_offset)
    off = cp.draw(cheap, cp.Dispersions(mass_sigma=0.0), 5, 2)
    assert np.array_equal(off.initial_offset, a[2].initial_offset) and off.truth_seed == a[2].truth_seed
    assert np.all(off.mass_true == off.mass_nominal)
    none = cp.draw(cheap, cp.Dispersions.none(), 5, 2)
    assert np.all(none.initial_offset == 0.0) and np.all(none.thrust_matrix == np.eye(3))
    assert none.truth_seed == cheap.truth.seed


# ------------------------------------------------------------------- dispersions reach the model
class Spy:
    """Records what the BASE TruthSim and core.Guidance receive (the campaign's subclasses call
    them through super())."""

    def __init__(self, monkeypatch):
        self.truth_init, self.propagate, self.steps, self.replans, self.guidance_cfg = [], [], [], [], []
        T, G = truth.TruthSim, core.Guidance
        t_init, t_prop, g_init, g_step, g_replan = T.__init__, T.propagate, G.__init__, G.step, G.replan
        spy = self

        def ti(self, orbit, masses, initial_states, *a, **k):
            spy.truth_init.append(dict(masses=np.array(masses, dtype=float),
                                       initial=np.array(initial_states, dtype=float), seed=k.get("seed")))
            return t_init(self, orbit, masses, initial_states, *a, **k)

        def tp(self, dt, accel_cmds=None, frame=None):
            spy.propagate.append(None if accel_cmds is None else np.array(accel_cmds, dtype=float))
            return t_prop(self, dt, accel_cmds, frame)

        def gi(self, orbit, config):
            spy.guidance_cfg.append(config)
            return g_init(self, orbit, config)

        def gs(self, t_s, states):
            out = g_step(self, t_s, states)
            spy.steps.append((float(t_s), np.array(states, dtype=float), out[0].copy(), out[1]))
            return out

        def gr(self, t_s, states):
            spy.replans.append((float(t_s), np.array(states, dtype=float)))
            return g_replan(self, t_s, states)

        monkeypatch.setattr(T, "__init__", ti)
        monkeypatch.setattr(T, "propagate", tp)
        monkeypatch.setattr(G, "__init__", gi)
        monkeypatch.setattr(G, "step", gs)
        monkeypatch.setattr(G, "replan", gr)


def _spy_run(monkeypatch, sc, disp, run=3, seed=11):
    spy = Spy(monkeypatch)
    spec = cp.CampaignSpec(sc, disp, seed=seed, dt=DT, avoidance=False)
    probe = {}
    out = cp.run_one(spec, run, probe)
    monkeypatch.undo()
    assert out["rows"][0]["status"] == "ok", out["rows"][0]["error"]
    return spy, probe["draw"], out["rows"]


def test_each_dispersion_reaches_the_model(monkeypatch, cheap):
    """For every dispersed parameter alone, the inputs of the truth (brahe TruthSim) and of the
    C guidance object differ from the nominal run's in exactly the way the draw says."""
    none = cp.Dispersions.none()
    nom, _, _ = _spy_run(monkeypatch, cheap, none)
    x0 = cheap.initial_states("lvlh")
    assert np.array_equal(nom.truth_init[0]["initial"], x0)
    assert np.array_equal(nom.truth_init[0]["masses"], cheap.masses)
    assert nom.truth_init[0]["seed"] == cheap.truth.seed
    assert all(np.array_equal(p, s[2]) for p, s in zip(nom.propagate, nom.steps))  # applied = commanded

    # initial relative states: the truth starts off-nominal, the guidance's first replan sees it
    spy, d, _ = _spy_run(monkeypatch, cheap, dataclasses.replace(none, initial_position_sigma=(5.0, 6.0, 7.0),
                                                                    initial_velocity_sigma=(1e-3, 2e-3, 3e-3)))
    assert np.any(d.initial_offset != 0.0)
    assert np.allclose(spy.truth_init[0]["initial"], x0 + d.initial_offset, rtol=0, atol=1e-12)
    first_states = core.lvlh_paper_order_to_xyz(spy.steps[0][1])
    assert np.allclose(first_states, x0 + d.initial_offset, rtol=0, atol=1e-6)
    assert not np.allclose(first_states, core.lvlh_paper_order_to_xyz(nom.steps[0][1]), rtol=0, atol=1e-3)

    # navigation error: the guidance receives the truth plus noise of the stated size
    spy, d, _ = _spy_run(monkeypatch, cheap, dataclasses.replace(none, navigation_position_sigma=0.5,
                                                                    navigation_velocity_sigma=1e-4))
    noise = core.lvlh_paper_order_to_xyz(spy.steps[0][1]) - core.lvlh_paper_order_to_xyz(nom.steps[0][1])
    assert np.all(noise != 0.0)
    assert np.abs(noise[:, :3]).max() < 5 * 0.5 and np.abs(noise[:, 3:]).max() < 5 * 1e-4
    # fresh noise at every measurement: no two replans see the same states (between replans the
    # guidance is handed its last measurement, which it does not read)
    at_replans = [s[1].tobytes() for s in spy.steps if s[3]]
    assert len(set(at_replans)) == len(at_replans) > 10

    # thruster scale factor and misalignment: the truth applies M u_cmd, M = R diag(scale)
    spy, d, _ = _spy_run(monkeypatch, cheap, dataclasses.replace(none, thrust_scale_sigma=0.05,
                                                                    thrust_misalignment_sigma_deg=2.0))
    assert np.all(d.thrust_scale != 1.0) and np.all(d.misalignment != 0.0)
    assert len(spy.propagate) == len(spy.steps) > 100
    for applied, (_, _, cmd, _) in zip(spy.propagate, spy.steps):
        assert np.allclose(applied, np.einsum("nij,nj->ni", d.thrust_matrix, cmd), rtol=1e-14, atol=0)
        if np.any(cmd != 0.0):
            assert not np.allclose(applied, cmd, rtol=1e-4, atol=0)
    for i in range(cheap.n_spacecraft):
        R = d.thrust_matrix[i] @ np.diag(1.0 / d.thrust_scale[i])
        assert np.allclose(R.T @ R, np.eye(3), atol=1e-14)  # a rotation
        assert math.degrees(math.acos((np.trace(R) - 1) / 2)) == pytest.approx(
            math.degrees(np.linalg.norm(d.misalignment[i])), rel=1e-6)

    # spacecraft mass: the truth gets the true masses, the guidance the nominal ones, and the
    # commanded acceleration is applied scaled by m_nominal / m_true
    spy, d, _ = _spy_run(monkeypatch, cheap, dataclasses.replace(none, mass_sigma=0.05))
    assert np.all(d.mass_true != cheap.masses)
    assert np.array_equal(spy.truth_init[0]["masses"], d.mass_true)
    assert np.array_equal(np.asarray(spy.guidance_cfg[0].masses, dtype=float), cheap.masses)
    k = next(i for i, s in enumerate(spy.steps) if np.all(s[2] != 0.0))
    assert np.allclose(spy.propagate[k], spy.steps[k][2] * (cheap.masses / d.mass_true)[:, None], rtol=1e-14, atol=0)

    # perturbation seed: the truth gets the run's seed (micrometeoroids), not the scenario's
    spy, d, _ = _spy_run(monkeypatch, cheap, dataclasses.replace(none, perturbation_seed=True))
    assert spy.truth_init[0]["seed"] == d.truth_seed != cheap.truth.seed
    spy2, d2, _ = _spy_run(monkeypatch, cheap, dataclasses.replace(none, perturbation_seed=True), run=4)
    assert spy2.truth_init[0]["seed"] == d2.truth_seed != d.truth_seed

    # replan timing jitter: the C guidance replans at the schedule's instants plus the draws
    sig = 3.0
    spy, d, _ = _spy_run(monkeypatch, cheap, dataclasses.replace(none, replan_jitter_sigma=sig))
    g = cheap.guidance
    sched = closedloop.replan_instants(cheap.window.t1, cheap.window.t2, g.replan_every,
                                       g.final_replan_every, g.final_window)
    times = np.array([t for t, _ in spy.replans])
    assert len(times) == len(sched) and times[0] == sched[0]
    dj = times[1:] - sched[1:]
    assert np.all(dj != 0.0) and np.all(np.abs(dj) <= 3 * sig + 1e-9)
    nom_times = np.array([s[0] for s in nom.steps if s[3]])
    assert np.allclose(nom_times, sched, rtol=0, atol=1e-6)


def test_dispersions_not_applied_is_an_error(monkeypatch, cheap):
    """If closedloop stopped building its truth through the truth_factory it is given, the
    campaign's subclass would be bypassed: the run must fail loudly, not run undispersed."""
    real_run = closedloop.run

    def ignores_truth_factory(sc, truth_factory=None, **kw):  # as if closedloop used TruthSim directly
        return real_run(sc, **kw)

    monkeypatch.setattr(closedloop, "run", ignores_truth_factory)
    out = cp.run_one(cp.CampaignSpec(cheap, cp.DEFAULT_DISPERSIONS, seed=1, dt=DT, avoidance=False), 0)
    assert out["rows"][0]["status"] == "error"
    assert "dispersions not applied" in out["rows"][0]["error"]
    assert "built 0 truth and 1 guidance" in out["rows"][0]["error"]


def test_campaign_swaps_no_module_classes(monkeypatch, cheap):
    """The dispersions go in through closedloop.run's factories: during a run, ffcore.truth.TruthSim
    and ffcore.core.Guidance stay the library's classes (nothing module-level is substituted)."""
    real_t, real_g, real_run = truth.TruthSim, core.Guidance, closedloop.run
    seen = {}

    def watching(sc, **kw):
        seen.update(truth=truth.TruthSim, guidance=core.Guidance, tf=kw.get("truth_factory"),
                    gf=kw.get("guidance_factory"))
        return real_run(sc, **kw)

    monkeypatch.setattr(closedloop, "run", watching)
    out = cp.run_one(cp.CampaignSpec(cheap, cp.DEFAULT_DISPERSIONS, seed=1, dt=DT, avoidance=False), 0)
    assert out["rows"][0]["status"] == "ok", out["rows"][0]["error"]
    assert seen["truth"] is real_t and seen["guidance"] is real_g
    assert issubclass(seen["tf"], real_t) and seen["tf"] is not real_t
    assert issubclass(seen["gf"], real_g) and seen["gf"] is not real_g


def test_guidance_factory_only_with_c_guidance(cheap):
    """guidance_factory builds the C guidance object; with the Python oracle it is refused."""
    with pytest.raises(ValueError, match="guidance_factory"):
        closedloop.run(cheap, dt=DT, guidance="python", guidance_factory=core.Guidance)


# ------------------------------------------------------------------- reproducibility, dask
@pytest.fixture(scope="module")
def table_1worker(tmp_path_factory, spec):
    out = tmp_path_factory.mktemp("c1")
    s = cp.run_campaign(spec, 12, out, workers=1, figures=False)
    assert s["timing"]["workers"] == 1 and s["runs_ok"] == 12 and not s["lost"]
    return cp.read_table(out)


def test_same_table_with_1_and_2_workers(tmp_path, spec, table_1worker, cluster2):
    """Identical table (every column, bit for bit) from 1 worker and from 2 workers of another
    cluster (reached by its scheduler address), whose finishing order differs; and equal to
    the runs recomputed in this process in reverse order."""
    s = cp.run_campaign(spec, 12, tmp_path, scheduler=cluster2.scheduler_address, figures=False)
    assert s["timing"]["workers"] == 2
    pids = {t for t in os.listdir(tmp_path)}
    assert "runs.parquet" in pids and "parts" not in pids
    t2 = cp.read_table(tmp_path)
    assert len(t2) == 12 * 3 and [r["run"] for r in t2[::3]] == list(range(12))
    _rows_equal(table_1worker, t2)
    local = [r for k in (11, 5, 0) for r in cp.replay(spec, k)]
    local.sort(key=lambda r: (r["run"], r["sc_index"]))
    _rows_equal([r for r in t2 if r["run"] in (0, 5, 11)], local)


@pytest.fixture(scope="module")
def cli_cluster(tmp_path_factory):
    """A real multi-process cluster started from the command line, as on a cluster's nodes:
    ``dask scheduler`` and two ``dask worker`` processes (one thread each), each a separate
    process group with this checkout's ffcore on its PYTHONPATH. Yields the scheduler address;
    stops the three processes (their groups) afterwards."""
    from distributed import Client

    dask = os.path.join(os.path.dirname(sys.executable), "dask")
    if not os.path.exists(dask):
        pytest.skip("no dask command next to %s" % sys.executable)
    d = tmp_path_factory.mktemp("cli-cluster")
    sched_file = str(d / "scheduler.json")
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(os.path.abspath(cp.__file__))))
    procs = []

    def start(*args, log):
        with open(d / log, "w") as f:
            procs.append(subprocess.Popen([dask, *args], env=env, cwd=str(d), stdout=f, stderr=subprocess.STDOUT,
                                          start_new_session=True))

    try:
        start("scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard", "--scheduler-file", sched_file,
              log="scheduler.log")
        for w in (1, 2):
            start("worker", "--scheduler-file", sched_file, "--nthreads", "1", "--nworkers", "1", "--no-dashboard",
                  "--name", "cli-worker-%d" % w, log="worker-%d.log" % w)
        t0 = time.time()
        while not os.path.exists(sched_file) and time.time() - t0 < 60:
            time.sleep(0.2)
        with Client(scheduler_file=sched_file, timeout="60s") as client:
            client.wait_for_workers(2, timeout=120)
            address = client.scheduler.address
            pids = set(client.run(os.getpid).values())
        assert len(pids) == 2 and os.getpid() not in pids
        yield address
    finally:
        for p in procs[::-1]:
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGTERM)
        for p in procs:
            try:
                p.wait(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait(timeout=30)


def test_command_line_cluster_gives_the_local_table(tmp_path, table_1worker, cli_cluster):
    """``ffcore campaign --scheduler tcp://...`` (the CLI, in its own process) against a scheduler
    and two workers started with ``dask scheduler`` / ``dask worker``; expected: the same table,
    bit for bit, as the 1-worker local cluster's first 8 runs, with both workers used."""
    f = tmp_path / "cheap.json"
    f.write_text(json.dumps(cheap_dict()))
    out = tmp_path / "out"
    p = subprocess.run([sys.executable, "-m", "ffcore", "campaign", "--scenario", str(f), "--runs", "8",
                        "--seed", "7", "--dt", repr(DT), "--scheduler", cli_cluster, "--out", str(out),
                        "--no-figures", "--no-progress", "--json"],
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr
    summary = json.loads(p.stdout.strip().splitlines()[-1])
    assert summary["timing"]["workers"] == 2 and summary["runs_ok"] == 8 and not summary["lost"]
    assert len(summary["timing"]["worker_rss_mb"]) == 2
    _rows_equal(cp.read_table(out), [r for r in table_1worker if r["run"] < 8])


def test_resume_skips_runs_and_refuses_another_campaign(tmp_path, spec, table_1worker, cluster2):
    s = cp.run_campaign(spec, 5, tmp_path, scheduler=cluster2.scheduler_address, figures=False)
    assert s["timing"]["runs_this_session"] == 5
    with pytest.raises(cp.CampaignError, match="--resume"):
        cp.run_campaign(spec, 8, tmp_path, scheduler=cluster2.scheduler_address)
    done = []
    s = cp.run_campaign(spec, 8, tmp_path, scheduler=cluster2.scheduler_address, resume=True, figures=False,
                        on_result=lambda n, c: done.append(n))
    assert s["timing"]["runs_this_session"] == 3 and done == [1, 2, 3]
    _rows_equal(cp.read_table(tmp_path), [r for r in table_1worker if r["run"] < 8])
    s = cp.run_campaign(spec, 8, tmp_path, scheduler=cluster2.scheduler_address, resume=True, figures=False)
    assert s["timing"]["runs_this_session"] == 0 and s["runs"] == 8
    other = cp.CampaignSpec(spec.scenario, spec.dispersions, seed=spec.seed + 1, dt=DT)
    before = sorted(os.listdir(tmp_path))
    with pytest.raises(cp.CampaignError, match="different campaign"):
        cp.run_campaign(other, 8, tmp_path, scheduler=cluster2.scheduler_address, resume=True)
    assert sorted(os.listdir(tmp_path)) == before


def test_a_raising_run_is_recorded(tmp_path, cheap, cluster2):
    spec = cp.CampaignSpec(cheap, cp.DEFAULT_DISPERSIONS, seed=7, dt=DT, inject_failures=(2,))
    s = cp.run_campaign(spec, 4, tmp_path, scheduler=cluster2.scheduler_address, figures=False)
    rows = cp.read_table(tmp_path)
    assert len(rows) == 12
    bad = [r for r in rows if r["run"] == 2]
    assert [r["status"] for r in bad] == ["error"] * 3
    assert all("RuntimeError: injected failure of run 2" in r["error"] for r in bad)
    assert all(math.isnan(r["final_position_error"]) for r in bad)
    assert all(r["status"] == "ok" for r in rows if r["run"] != 2)
    assert s["runs_error"] == 1 and s["worst"]["errors"][0]["run"] == 2
    assert s["probability"]["miss_target"]["runs"] == 4  # an error counts as a miss
    # --resume does not redo it (it is recorded), and it stays recorded
    s = cp.run_campaign(spec, 4, tmp_path, scheduler=cluster2.scheduler_address, resume=True, figures=False)
    assert s["timing"]["runs_this_session"] == 0 and s["runs_error"] == 1


def test_killed_worker_has_its_runs_redone(tmp_path, spec, table_1worker):
    """SIGKILL one worker process of a 2-worker local cluster while it runs a task: the
    scheduler reruns its tasks elsewhere (or on the nanny's restarted worker); the table holds
    every run exactly once, equal to the 1-worker table."""
    killed = {}

    def kill_one(n_done, client):
        if killed or n_done < 2:
            return
        proc = client.processing()
        busy = [w for w, keys in proc.items() if keys]
        if not busy:
            return
        w = busy[0]
        pid = client.run(os.getpid, workers=[w])[w]
        killed.update(worker=w, pid=pid, keys=list(proc[w]))
        os.kill(pid, signal.SIGKILL)

    s = cp.run_campaign(spec, 12, tmp_path, workers=2, figures=False, on_result=kill_one)
    assert killed and killed["keys"], "no worker was killed"
    assert not s["lost"]
    rows = cp.read_table(tmp_path)
    assert [(r["run"], r["sc_index"]) for r in rows] == [(k, i) for k in range(12) for i in range(3)]
    killed_runs = {int(k.split("-")[2]) for k in killed["keys"]}
    assert killed_runs and all(any(r["run"] == k and r["status"] == "ok" for r in rows) for k in killed_runs)
    _rows_equal(rows, table_1worker)


# ------------------------------------------------------------------------- CLI, bad input
def _cli(argv):
    parser = argparse.ArgumentParser(prog="ffcore")
    sub = parser.add_subparsers(dest="command", required=True)
    cp.add_campaign_parser(sub)
    args = parser.parse_args(["campaign"] + argv)
    return args.handler(args)


@pytest.mark.parametrize("block, field", [
    ({"mass_sigma": -0.1}, "dispersions.mass_sigma"),
    ({"mass_sigma": "big"}, "dispersions.mass_sigma"),
    ({"initial_position_sigma": [1.0, 2.0]}, "dispersions.initial_position_sigma"),
    ({"initial_velocity_sigma": [1.0, 2.0, -3.0]}, "dispersions.initial_velocity_sigma[2]"),
    ({"thrust_scael_sigma": 0.01}, "dispersions.thrust_scael_sigma"),
    ({"perturbation_seed": 1}, "dispersions.perturbation_seed"),
    ({"replan_jitter_sigma": 20.0}, "dispersions.replan_jitter_sigma"),
    ([1, 2], "dispersions"),
])
def test_malformed_dispersions_exit_2_nothing_written(tmp_path, capsys, block, field):
    f = tmp_path / "s.json"
    f.write_text(json.dumps(cheap_dict(block)))
    out = tmp_path / "out"
    assert _cli(["--scenario", str(f), "--runs", "3", "--out", str(out), "--workers", "1"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and field + ":" in err[0], err
    assert not out.exists()


def test_unreachable_scheduler_exit_2_nothing_written(tmp_path, capsys):
    f = tmp_path / "s.json"
    f.write_text(json.dumps(cheap_dict({})))
    out = tmp_path / "out"
    t = time.perf_counter()
    assert _cli(["--scenario", str(f), "--runs", "3", "--out", str(out), "--scheduler", "tcp://127.0.0.1:9",
                 "--scheduler-timeout", "2"]) == 2
    assert time.perf_counter() - t < 30
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--scheduler" in err[0] and "tcp://127.0.0.1:9" in err[0], err
    assert not out.exists()


def test_existing_output_without_resume_exit_2_untouched(tmp_path, capsys, cluster2):
    f = tmp_path / "s.json"
    f.write_text(json.dumps(cheap_dict({})))
    out = tmp_path / "out"
    base = ["--scenario", str(f), "--out", str(out), "--dt", str(DT), "--no-figures", "--no-progress"]
    assert _cli(base + ["--runs", "2", "--scheduler", cluster2.scheduler_address]) == 0
    snap = {p: (out / p).stat().st_mtime_ns for p in os.listdir(out)}
    capsys.readouterr()
    assert _cli(base + ["--runs", "3", "--scheduler", cluster2.scheduler_address]) == 2
    assert "--resume" in capsys.readouterr().err
    assert {p: (out / p).stat().st_mtime_ns for p in os.listdir(out)} == snap


def test_short_campaign_summary_figures_and_replay(tmp_path, capsys, cluster2):
    """A 24-run campaign of the cheap gto through the CLI (default dispersions, avoidance on):
    summary percentiles, probabilities with intervals, worst runs with replay commands that
    reproduce their rows exactly (also from the CSV table), figures."""
    f = tmp_path / "s.json"
    f.write_text(json.dumps(cheap_dict({})))
    out = tmp_path / "out"
    base = ["--scenario", str(f), "--out", str(out), "--dt", str(DT), "--seed", "3"]
    assert _cli(base + ["--runs", "24", "--scheduler", cluster2.scheduler_address, "--csv", "--json"]) == 0
    cap = capsys.readouterr()
    s = json.loads(cap.out)
    assert "campaign [" in cap.err  # progress bar on stderr
    assert sorted(os.listdir(out)) == ["campaign.json", "figures", "runs.csv", "summary.json", "summary.txt"]
    assert len(os.listdir(out / "figures")) == 3
    assert s["runs"] == s["runs_ok"] == 24
    for nm in ("SC1", "SC2", "SC3"):
        p = s["spacecraft"][nm]["final_position_error"]
        assert 0 < p["p50"] <= p["p90"] <= p["p99"] <= p["max"]
        assert 0.4 < s["spacecraft"][nm]["delta_v"]["p50"] < 1.0
    ca = s["closest_approach"]
    assert ca["min"] <= ca["p1"] <= ca["p10"] <= ca["p50"] and ca["min"] >= 0.85 * 100.0  # avoidance on
    for key in ("violate_rho_min", "miss_target", "miss_position", "miss_velocity"):
        pr = s["probability"][key]
        lo, hi = pr["clopper_pearson95"]
        wl, wh = pr["wilson95"]
        assert 0.0 <= lo <= pr["p"] <= hi <= 1.0 and 0.0 <= wl <= pr["p"] <= wh <= 1.0
    worst = s["worst"]["closest_approach"][0]
    assert worst["value"] == ca["min"] and "--replay %d" % worst["run"] in worst["replay"]
    argv = worst["replay"].split()[2:]  # drop "ffcore campaign"
    assert _cli(argv) == 0
    cap = capsys.readouterr()
    assert "reproduces its rows" in cap.err
    rows = [json.loads(line) for line in cap.out.splitlines()]
    _rows_equal(rows, [r for r in cp.read_table(out) if r["run"] == worst["run"]])
    text = (out / "summary.txt").read_text()
    assert "P(closest approach < rho_min" in text and "Clopper-Pearson" in text


def test_campaign_subcommand_runs_as_a_module(tmp_path):
    """python -m ffcore.campaign (the same parser the ffcore CLI gets) exits 2 on bad input."""
    f = tmp_path / "s.json"
    f.write_text(json.dumps(cheap_dict({"mass_sigma": 2})))
    p = subprocess.run([sys.executable, "-m", "ffcore.campaign", "--scenario", str(f), "--runs", "2",
                        "--out", str(tmp_path / "o")], capture_output=True, text=True, timeout=120)
    assert p.returncode == 2 and "dispersions.mass_sigma" in p.stderr and not (tmp_path / "o").exists()


@pytest.mark.slow
def test_gto_campaign_full_fidelity(tmp_path):
    """20 runs of the real gto (every perturbation, 2000 steps, 10 s truth steps, avoidance on,
    default dispersions) on 2 local workers."""
    sc, disp = cp.load_campaign("gto")
    s = cp.run_campaign(cp.CampaignSpec(sc, disp, seed=0), 20, tmp_path, workers=2)
    assert s["runs_ok"] == 20
    assert s["closest_approach"]["min"] >= 0.85 * sc.avoidance.rho_min
    print(cp.format_summary(s))


def test_confidence_intervals():
    """Clopper-Pearson: 0/10 -> [0, 1 - 0.025^(1/10)]; symmetric; Wilson 5/10 centred at 0.5;
    both contain the estimate and shrink with n."""
    lo, hi = cp.clopper_pearson(0, 10)
    assert lo == 0.0 and hi == pytest.approx(1 - 0.025 ** 0.1, rel=1e-10)
    lo2, hi2 = cp.clopper_pearson(10, 10)
    assert hi2 == 1.0 and lo2 == pytest.approx(0.025 ** 0.1, rel=1e-10)
    wl, wh = cp.wilson(5, 10)
    assert (wl + wh) / 2 == pytest.approx(0.5, abs=1e-12) and wh - wl == pytest.approx(0.5268, abs=1e-3)
    assert cp.wilson(0, 8) == (0.0, pytest.approx(0.3244, abs=1e-4))
    a, b = cp.clopper_pearson(30, 1000), cp.clopper_pearson(3, 100)
    assert a[0] < 0.03 < a[1] and b[1] - b[0] > a[1] - a[0]
