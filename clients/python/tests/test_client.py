"""The hand layer against a live dpcap server (``DPCAP_URL``, ``DPCAP_TOKEN``; the suite's
tests/tests/python_client.rs starts one with embedded workers): every job kind submitted, waited
for and read back as frames whose columns, dtypes and values equal the server's JSON answers."""

import math
import os

import httpx
import polars as pl
import pytest

from dpcap_client import Client, JobFailed, Level1, ProblemError

URL = os.environ.get("DPCAP_URL", "")
TOKEN = os.environ.get("DPCAP_TOKEN") or None

pytestmark = pytest.mark.skipif(not URL, reason="needs a live server: DPCAP_URL")


@pytest.fixture(scope="module")
def c() -> Client:
    return Client(URL, token=TOKEN)


def get_json(path: str, **params):
    answer = httpx.get(f"{URL}{path}", params=params, timeout=120)
    answer.raise_for_status()
    return answer.json()


@pytest.fixture(scope="module")
def sweep(c: Client):
    job = c.submit_sweep(vessel="tug-model", speeds_kn=[6, 9], directions_deg=[0, 90], duration_s=20)
    assert (job.kind, job.total) == ("sweep", 4)
    return c.wait(job, progress=False)


def test_a_sweep_reads_back_as_its_polar_cases_and_series(c: Client, sweep):
    assert sweep.status == "done" and sweep.done == sweep.total == 4
    polar = c.polar(sweep)
    doc = get_json(f"/api/v1/jobs/{sweep.id}/polar")
    assert polar.columns == ["direction_deg", "dynamic_limit_kn", "static_limit_kn"]
    assert polar.schema["direction_deg"] == pl.Float64
    assert polar["direction_deg"].to_list() == doc["directions_deg"]
    assert polar["static_limit_kn"].to_list() == doc["static_limit_kn"]
    assert polar["dynamic_limit_kn"].to_list() == doc["dynamic_limit_kn"]

    cases = c.cases(sweep)
    listed = get_json(f"/api/v1/jobs/{sweep.id}/cases")
    assert cases.height == len(listed) == 4
    assert cases.schema["passed"] == pl.Boolean and cases.schema["speed_kn"] == pl.Float64
    for key in ["case", "speed_kn", "direction_deg", "seed", "passed", "max_position_error_m"]:
        assert cases[key].to_list() == [b[key] for b in listed], key

    series = c.timeseries(sweep, 0)
    raw = get_json(f"/api/v1/jobs/{sweep.id}/cases/0/timeseries")
    assert series.columns[0] == "t_s" and series["t_s"].is_sorted()
    assert set(series.columns) == set(raw)
    assert series["x_m"].to_list() == raw["x_m"]
    assert series.to_pandas().set_index("t_s").index.name == "t_s"


def test_a_scenario_is_a_series_indexed_by_time(c: Client):
    job = c.wait(c.submit_scenario("paper-joystick"), progress=False)
    assert job.kind == "scenario"
    series = c.timeseries(job)
    raw = get_json(f"/api/v1/jobs/{job.id}/timeseries")
    assert series.height == len(raw["t_s"]) and series["t_s"].to_list() == raw["t_s"]
    assert all(series.schema[name] == pl.Float64 for name in series.columns)


def test_level1_is_typed_with_its_table_as_a_frame(c: Client):
    l1 = c.level1("psv-80")
    report = get_json("/api/v1/vessels/psv-80/level1")
    assert isinstance(l1, Level1)
    assert l1.notation == report["notation"] == "DP capability-L1(8, 6, 5, 3)"
    assert l1.numbers == report["numbers"]
    t = l1.table
    assert t.height == len(report["directions_deg"]) == 36
    assert t["intact_dp_number"].to_list() == report["intact"]["dp_number"]
    assert t["worst_case_limit_wind_mps"].to_list() == report["worst_case"]["limit_wind_mps"]
    assert t.schema["intact_dp_number"] == pl.Int64
    assert c.level1("psv-80", edition="2016", directions="0,90").table.height == 2


def test_a_level3_study_is_submitted_and_read(c: Client):
    job = c.submit_level3("psv-80", directions_deg=[90.0], seeds=1, duration_s=300.0)
    job = c.wait(job, progress=False)
    answer = c.level3(job)
    assert answer["complete"] and answer["report"]["directions_deg"] == [90.0]
    cases = c.cases(job)
    listed = get_json(f"/api/v1/jobs/{job.id}/cases")
    assert cases["dp_number"].to_list() == [s["dp_number"] for s in listed]
    assert cases["limit_wind_mps"].to_list() == [s["limit_wind_mps"] for s in listed]


def gale() -> bytes:
    """Five days of a North Sea gale in NORA3's columns (its waves written TOWARDS)."""
    rows = ["#NORA3_wave_sub DATA. LONGITUDE:1.3358, LATITUDE:53.3249",
            "#NORA3_wind_sub DATA. LONGITUDE:1.32, LATITUDE:53.3237",
            "time,wind_speed_10m,wind_direction_10m,hs,tp,thq"]
    for h in range(120):
        x = (1.0 - abs(h - 60) / 60.0) ** 2
        rows.append(f"2000-01-{1 + h // 24:02} {h % 24:02}:00:00,{5 + 25 * x:.2f},"
                    f"{250 + 0.3 * h:.1f},{0.6 + 6 * x:.2f},{5 + 7 * x:.2f},{70 + 0.3 * h:.1f}")
    return ("\n".join(rows) + "\n").encode()


def test_operability_at_a_built_in_site(c: Client):
    job = c.wait(c.submit_operability("psv-80", site="north-atlantic",
                                      headings_deg={"from": 0, "to": 330, "step": 30}),
                 progress=False)
    answer = c.operability(job)
    assert answer == get_json(f"/api/v1/jobs/{job.id}/operability")
    assert len(answer["intact"]["workable_share"]) == 12


def test_operability_over_an_uploaded_hindcast_reads_back_per_step(c: Client):
    hindcast = c.upload_hindcast(gale(), name="gale.csv")
    job = c.wait(c.submit_operability("psv-80", hindcast=hindcast, failures=True,
                                      headings_deg={"from": 0, "to": 330, "step": 30}),
                 progress=False)
    answer = c.operability(job)
    steps = c.operability_steps(job)
    # each heading's intact share is its steps' workable mean
    intact = steps.filter(pl.col("condition") == "intact")
    assert intact.height == 120 * 12
    for k, heading in enumerate(answer["headings_deg"]):
        at = intact.filter(pl.col("heading_deg") == heading)["workable"]
        assert math.isclose(at.mean(), answer["intact"]["workable_share"][k], abs_tol=1e-12), heading


def test_a_study_reads_back_as_its_variants(c: Client):
    job = c.wait(c.submit_study("psv-80", axes={"thrusters.BT1.power_kw": [800, 900, 1000]},
                                links={"thrusters.BT2.power_kw": "thrusters.BT1.power_kw"},
                                target="L1(0, 0, NA, 4)", details=False),
                 progress=False)
    report = c.study(job)
    assert report["least"]["value"] == 1000.0
    variants = c.study_variants(job)
    assert variants.height == 3
    assert variants["installed_power_kw"].to_list() == [v["installed_power_kw"] for v in report["variants"]]
    assert variants["notation"].to_list() == [v["level1"]["notation"] for v in report["variants"]]
    assert variants.schema["D"] == pl.Int64


def test_a_refused_request_raises_one_problem_error_with_its_fields(c: Client):
    with pytest.raises(ProblemError) as refused:
        c.submit_sweep(vessel="tug-model", speeds_kn=[6], directions_deg=[0], duration_s=-1)
    e = refused.value
    assert e.status == 422 and e.title == "invalid input"
    assert "duration_s" in e.detail
    assert e.errors[0]["field"] == "duration_s"
    with pytest.raises(ProblemError) as missing:
        c.job(999999)
    assert missing.value.status == 404


def test_a_cancelled_job_raises_when_waited_for(c: Client):
    job = c.submit_sweep(vessel="tug-model", speeds_kn=[6], directions_deg=list(range(0, 360, 10)),
                         duration_s=3600)
    cancel = httpx.delete(f"{URL}/api/v1/jobs/{job.id}",
                          headers={"Authorization": f"Bearer {TOKEN}"} if TOKEN else {})
    assert cancel.status_code == 200, cancel.text
    with pytest.raises(JobFailed) as ended:
        c.wait(job, progress=False)
    assert ended.value.job.status == "cancelled"
    assert c.wait(job, progress=False, check=False).status == "cancelled"
