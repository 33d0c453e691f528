"""The hand-written layer over the generated one (``dpcap_client.generated``, from the server's
OpenAPI document): jobs submitted with keyword arguments, followed to their end with a progress
bar, and results as polars DataFrames read from the server's Parquet answers.

Every request is built by the generated layer (its paths, parameters and bodies); this layer
sends it, turns an RFC 9457 problem into :class:`ProblemError`, and reads the answer.
"""

from __future__ import annotations

import io
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterator

import httpx
import polars as pl

from .generated import AuthenticatedClient
from .generated import Client as _PlainClient
from .generated.api.hindcasts import upload_hindcast
from .generated.api.jobs import get_job, submit_job
from .generated.api.results import (
    case_timeseries,
    job_cases,
    job_level3,
    job_operability,
    job_polar,
    job_study,
    job_timeseries,
)
from .generated.api.vessels import vessel_level1
from .generated.models import (
    CasesFormat,
    Edition,
    Format,
    Level3Request,
    OperabilityJobRequest,
    ScenarioRequest,
    StudyRequest,
    SweepRequest,
)
from .generated.types import UNSET, File


class ProblemError(Exception):
    """An error answer of the service: its RFC 9457 problem's fields."""

    def __init__(self, status: int, title: str, detail: str, errors: list[dict[str, str]]):
        self.status = status
        self.title = title
        self.detail = detail
        #: The invalid fields, each ``{"field": ..., "reason": ...}``.
        self.errors = errors
        super().__init__(f"{status} {title}: {detail}")

    @classmethod
    def from_response(cls, response: httpx.Response) -> "ProblemError":
        try:
            body = response.json()
        except ValueError:
            body = {}
        if not isinstance(body, dict):
            body = {}
        return cls(
            status=int(body.get("status", response.status_code)),
            title=str(body.get("title", response.reason_phrase)),
            detail=str(body.get("detail", response.text)),
            errors=list(body.get("errors", [])),
        )


class JobFailed(Exception):
    """A job that ended failed or cancelled, with its document."""

    def __init__(self, job: "Job"):
        self.job = job
        super().__init__(f"job {job.id} {job.status}: {job.doc.get('error') or ''}".rstrip(": "))


@dataclass(frozen=True)
class Job:
    """A job as the service last described it (``GET /api/v1/jobs/{id}``, or the 202 answer)."""

    id: int
    kind: str
    status: str
    vessel: str
    revision: int
    #: Finished cases (reused ones included) and all cases.
    done: int
    total: int
    reused: int
    doc: dict[str, Any] = field(repr=False, compare=False)

    @classmethod
    def from_doc(cls, doc: dict[str, Any]) -> "Job":
        progress = doc.get("progress") or {"done": doc.get("reused", 0), "total": doc["total"]}
        return cls(
            id=int(doc["id"]),
            kind=str(doc["kind"]),
            status=str(doc["status"]),
            vessel=str(doc["vessel"]),
            revision=int(doc["revision"]),
            done=int(progress["done"]),
            total=int(progress["total"]),
            reused=int(doc.get("reused", 0)),
            doc=doc,
        )

    @property
    def ended(self) -> bool:
        return self.status in ("done", "failed", "cancelled")


@dataclass(frozen=True)
class Level1:
    """A vessel's DNV-ST-0111 Level 1 (the JSON of ``dpcap level1``), its table as a frame."""

    vessel: str
    edition: str
    #: e.g. ``DP capability-L1(8, 6, 5, 3)``
    notation: str
    #: ``{"A": 8, "B": 6, "C": 5, "D": 3}`` (C and D None without redundancy groups).
    numbers: dict[str, int | None]
    #: One row per direction: ``direction_deg``, the intact DP number and limiting wind, and
    #: with redundancy groups the worst case's and its group.
    table: pl.DataFrame
    report: dict[str, Any] = field(repr=False, compare=False)

    @classmethod
    def from_report(cls, report: dict[str, Any]) -> "Level1":
        columns: dict[str, list[Any]] = {
            "direction_deg": report["directions_deg"],
            "intact_dp_number": report["intact"]["dp_number"],
            "intact_limit_wind_mps": report["intact"]["limit_wind_mps"],
        }
        worst = report.get("worst_case")
        if worst:
            columns["worst_case_dp_number"] = worst["dp_number"]
            columns["worst_case_limit_wind_mps"] = worst["limit_wind_mps"]
            columns["worst_case_group"] = worst["group"]
        schema = {
            "direction_deg": pl.Float64,
            "intact_dp_number": pl.Int64,
            "intact_limit_wind_mps": pl.Float64,
            "worst_case_dp_number": pl.Int64,
            "worst_case_limit_wind_mps": pl.Float64,
            "worst_case_group": pl.String,
        }
        return cls(
            vessel=report["vessel"],
            edition=report["edition"],
            notation=report["notation"],
            numbers=report["numbers"],
            table=pl.DataFrame(columns, schema={k: schema[k] for k in columns}),
            report=report,
        )


def _job_id(job: "Job | int") -> int:
    return job.id if isinstance(job, Job) else int(job)


def _no_none(fields: dict[str, Any]) -> dict[str, Any]:
    return {k: v for k, v in fields.items() if v is not None}


class Client:
    """A dpcap service at ``url``; ``token`` for a server started with ``--token``."""

    def __init__(self, url: str, token: str | None = None, timeout: float = 120.0):
        self.url = url.rstrip("/")
        limits = httpx.Timeout(timeout)
        if token is None:
            self._api: AuthenticatedClient | _PlainClient = _PlainClient(
                base_url=self.url, timeout=limits
            )
        else:
            self._api = AuthenticatedClient(base_url=self.url, token=token, timeout=limits)

    # -- sending -------------------------------------------------------------------------------

    def _send(self, request: dict[str, Any]) -> httpx.Response:
        response = self._api.get_httpx_client().request(**request)
        if response.status_code >= 400:
            raise ProblemError.from_response(response)
        return response

    def _json(self, request: dict[str, Any]) -> Any:
        return self._send(request).json()

    def _frame(self, request: dict[str, Any]) -> pl.DataFrame:
        return pl.read_parquet(io.BytesIO(self._send(request).content))

    # -- jobs ----------------------------------------------------------------------------------

    def _submit(self, body: Any) -> Job:
        doc = self._json(submit_job._get_kwargs(body=body))
        return Job.from_doc(doc)

    def submit_sweep(
        self,
        vessel: str,
        speeds_kn: Any,
        directions_deg: Any,
        duration_s: float,
        **options: Any,
    ) -> Job:
        """A capability sweep (``dpcap sweep``): speeds and directions as lists or
        ``{"from", "to", "step"}``; other fields of the request (``seeds``, ``criteria``,
        ``adaptive_kn``, ...) by keyword."""
        fields = {"kind": "sweep", "vessel": vessel, "speeds_kn": speeds_kn,
                  "directions_deg": directions_deg, "duration_s": duration_s, **options}
        return self._submit(SweepRequest.from_dict(_no_none(fields)))

    def submit_scenario(self, scenario: Any = None, vessel: str | None = None, **options: Any) -> Job:
        """One time-domain scenario: a built-in scenario's name or a scenario document."""
        fields = {"kind": "scenario", "scenario": scenario, "vessel": vessel, **options}
        return self._submit(ScenarioRequest.from_dict(_no_none(fields)))

    def submit_level3(self, vessel: str, **options: Any) -> Job:
        """A DNV-ST-0111 Level 3 study (``dpcap level3``); its options (``directions_deg``,
        ``seeds``, ``failures``, ``duration_s``, ...) by keyword."""
        fields = {"kind": "level3", "vessel": vessel, "options": _no_none(options)}
        return self._submit(Level3Request.from_dict(_no_none(fields)))

    def upload_hindcast(self, source: str | bytes, name: str | None = None, **params: Any) -> str:
        """Stores a hindcast (a CSV or Parquet file's path, or its bytes) and returns its id;
        ``columns``, ``wind_convention``, ``current``, ``skip_gaps`` ... by keyword, as the
        upload's query parameters."""
        data = source if isinstance(source, bytes) else Path(source).read_bytes()
        request = upload_hindcast._get_kwargs(
            body=File(payload=io.BytesIO(data)), **_no_none({"name": name, **params})
        )
        return str(self._json(request)["id"])

    def submit_operability(
        self, vessel: str, hindcast: str | None = None, site: str | None = None, **options: Any
    ) -> Job:
        """Operability over an uploaded hindcast (its id) or a built-in site's scatter (its name);
        the options of ``dpcap operability`` (``headings_deg``, ``failures``,
        ``utilisation_limit``, ...) by keyword."""
        fields = {"kind": "operability", "vessel": vessel, "hindcast": hindcast, "site": site,
                  "options": _no_none(options)}
        return self._submit(OperabilityJobRequest.from_dict(_no_none(fields)))

    def submit_study(
        self,
        vessel: str,
        axes: dict[str, Any] | list[dict[str, Any]],
        links: dict[str, str] | list[dict[str, str]] | None = None,
        **options: Any,
    ) -> Job:
        """A design study (``dpcap study``): ``axes`` as ``{path: values}`` (values a list or
        ``{"from", "to", "step"}``), ``links`` as ``{path: axis_path}``; ``target``, ``design``,
        ``resolution``, ``edition``, ``details`` ... by keyword."""
        if isinstance(axes, dict):
            axes = [{"path": p, "values": v} for p, v in axes.items()]
        if isinstance(links, dict):
            links = [{"path": p, "follows": f} for p, f in links.items()]
        fields = {"kind": "study", "vessel": vessel, "axes": axes, "links": links, **options}
        return self._submit(StudyRequest.from_dict(_no_none(fields)))

    def job(self, job: Job | int) -> Job:
        return Job.from_doc(self._json(get_job._get_kwargs(_job_id(job))))

    def events(self, job: Job | int) -> Iterator[tuple[str, dict[str, Any]]]:
        """The job's server-sent events, (name, job document), up to its ``end``."""
        path = f"/api/v1/jobs/{_job_id(job)}/events"
        with self._api.get_httpx_client().stream("GET", path, timeout=None) as response:
            if response.status_code >= 400:
                response.read()
                raise ProblemError.from_response(response)
            name, data = None, []
            for line in response.iter_lines():
                if line.startswith("event:"):
                    name = line[len("event:"):].strip()
                elif line.startswith("data:"):
                    data.append(line[len("data:"):].strip())
                elif line == "" and name is not None:
                    yield name, json.loads("\n".join(data))
                    if name == "end":
                        return
                    name, data = None, []

    def wait(self, job: Job | int, progress: bool = True, check: bool = True) -> Job:
        """Follows the job's events to its end (a progress bar of its cases unless ``progress``
        is false) and returns it; raises :class:`JobFailed` if it failed or was cancelled (unless
        ``check`` is false)."""
        from tqdm.auto import tqdm

        last = self.job(job)
        bar = tqdm(total=last.total, initial=last.done, unit="case",
                   desc=f"job {last.id} ({last.kind})", disable=not progress)
        try:
            if not last.ended:
                for _, doc in self.events(last.id):
                    last = Job.from_doc(doc)
                    bar.total = last.total
                    bar.n = last.done
                    bar.refresh()
        finally:
            bar.close()
        if check and last.status != "done":
            raise JobFailed(last)
        return last

    # -- results -------------------------------------------------------------------------------

    def polar(self, job: Job | int) -> pl.DataFrame:
        """A sweep's polar: ``direction_deg``, ``static_limit_kn``, ``dynamic_limit_kn``."""
        return self._frame(job_polar._get_kwargs(_job_id(job), format_=Format.PARQUET))

    def cases(self, job: Job | int) -> pl.DataFrame:
        """Every finished case of a job, one row each (the ``/cases`` fields)."""
        return self._frame(job_cases._get_kwargs(_job_id(job), format_=CasesFormat.PARQUET))

    def timeseries(self, job: Job | int, case: int | None = None) -> pl.DataFrame:
        """A case's recorded channels (a scenario job's own without ``case``), sorted by the
        time ``t_s`` in the first column (pandas: ``.to_pandas().set_index("t_s")``)."""
        if case is None:
            request = job_timeseries._get_kwargs(_job_id(job), format_=Format.PARQUET)
        else:
            request = case_timeseries._get_kwargs(_job_id(job), case, format_=Format.PARQUET)
        frame = self._frame(request)
        return frame.sort("t_s") if "t_s" in frame.columns else frame

    def level1(self, vessel: str, edition: str | None = None, directions: str | None = None,
               revision: int | None = None) -> Level1:
        """The vessel's DNV-ST-0111 Level 1 (``directions`` as ``0:350:10`` or ``0,90``)."""
        request = vessel_level1._get_kwargs(
            vessel,
            revision=UNSET if revision is None else revision,
            edition=UNSET if edition is None else Edition(edition),
            directions=UNSET if directions is None else directions,
        )
        return Level1.from_report(self._json(request))

    def level3(self, job: Job | int) -> dict[str, Any]:
        """A Level 3 study's answer (``report`` once complete, ``searches`` so far)."""
        return self._json(job_level3._get_kwargs(_job_id(job)))

    def operability(self, job: Job | int) -> dict[str, Any]:
        """An operability question's answer, the JSON of ``dpcap operability``."""
        return self._json(job_operability._get_kwargs(_job_id(job)))

    def operability_steps(self, job: Job | int) -> pl.DataFrame:
        """An operability question's steps: one row per step, condition and heading."""
        return self._frame(job_operability._get_kwargs(_job_id(job), format_=Format.PARQUET))

    def study(self, job: Job | int) -> dict[str, Any]:
        """A design study's report, the JSON of ``dpcap study``."""
        return self._json(job_study._get_kwargs(_job_id(job)))

    def study_variants(self, job: Job | int) -> pl.DataFrame:
        """A design study's variants, one row each (its values by path, installed power and
        thrust, status, notation, A to D, mean limiting winds)."""
        return self._frame(job_study._get_kwargs(_job_id(job), format_=Format.PARQUET))
