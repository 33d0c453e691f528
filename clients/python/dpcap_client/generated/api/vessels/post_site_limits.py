from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.axes import Axes
from ...models.edition import Edition
from ...models.problem_body import ProblemBody
from ...models.site_limits_body import SiteLimitsBody
from ...models.site_limits_doc import SiteLimitsDoc
from ...models.table_format import TableFormat
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    name: str,
    *,
    body: SiteLimitsBody,
    revision: int | Unset = UNSET,
    directions: str | Unset = UNSET,
    waves_offset_deg: float | Unset = UNSET,
    current_offset_deg: float | Unset = UNSET,
    failures: bool | Unset = UNSET,
    dynamic_factor: float | Unset = UNSET,
    edition: Edition | Unset = UNSET,
    fx_n: float | Unset = UNSET,
    fy_n: float | Unset = UNSET,
    mz_nm: float | Unset = UNSET,
    axes: Axes | Unset = UNSET,
    format_: TableFormat | Unset = UNSET,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}


    

    params: dict[str, Any] = {}

    params["revision"] = revision

    params["directions"] = directions

    params["waves_offset_deg"] = waves_offset_deg

    params["current_offset_deg"] = current_offset_deg

    params["failures"] = failures

    params["dynamic_factor"] = dynamic_factor

    json_edition: str | Unset = UNSET
    if not isinstance(edition, Unset):
        json_edition = edition.value

    params["edition"] = json_edition

    params["fx_n"] = fx_n

    params["fy_n"] = fy_n

    params["mz_nm"] = mz_nm

    json_axes: str | Unset = UNSET
    if not isinstance(axes, Unset):
        json_axes = axes.value

    params["axes"] = json_axes

    json_format_: str | Unset = UNSET
    if not isinstance(format_, Unset):
        json_format_ = format_.value

    params["format"] = json_format_


    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}


    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/api/v1/vessels/{name}/site-limits".format(name=quote(str(name), safe=""),),
        "params": params,
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> ProblemBody | SiteLimitsDoc | None:
    if response.status_code == 200:
        response_200 = SiteLimitsDoc.from_dict(response.json())



        return response_200

    if response.status_code == 400:
        response_400 = ProblemBody.from_dict(response.json())



        return response_400

    if response.status_code == 401:
        response_401 = ProblemBody.from_dict(response.json())



        return response_401

    if response.status_code == 404:
        response_404 = ProblemBody.from_dict(response.json())



        return response_404

    if response.status_code == 413:
        response_413 = ProblemBody.from_dict(response.json())



        return response_413

    if response.status_code == 422:
        response_422 = ProblemBody.from_dict(response.json())



        return response_422

    if response.status_code == 500:
        response_500 = ProblemBody.from_dict(response.json())



        return response_500

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[ProblemBody | SiteLimitsDoc]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    name: str,
    *,
    client: AuthenticatedClient,
    body: SiteLimitsBody,
    revision: int | Unset = UNSET,
    directions: str | Unset = UNSET,
    waves_offset_deg: float | Unset = UNSET,
    current_offset_deg: float | Unset = UNSET,
    failures: bool | Unset = UNSET,
    dynamic_factor: float | Unset = UNSET,
    edition: Edition | Unset = UNSET,
    fx_n: float | Unset = UNSET,
    fy_n: float | Unset = UNSET,
    mz_nm: float | Unset = UNSET,
    axes: Axes | Unset = UNSET,
    format_: TableFormat | Unset = UNSET,

) -> Response[ProblemBody | SiteLimitsDoc]:
    """ 
    Args:
        name (str):
        revision (int | Unset):
        directions (str | Unset):
        waves_offset_deg (float | Unset):
        current_offset_deg (float | Unset):
        failures (bool | Unset):
        dynamic_factor (float | Unset):
        edition (Edition | Unset): Which text of DNV-ST-0111 a computation follows where the
            editions differ (cycloidal eta1,
            permanent-magnet eta_M, ventilation, skeg interaction, the total thrust loss).
        fx_n (float | Unset):
        fy_n (float | Unset):
        mz_nm (float | Unset):
        axes (Axes | Unset): The axes an external force is given in.
        format_ (TableFormat | Unset): The `format` of the endpoints that answer JSON (the
            default) or CSV, and no Parquet: the
            schema their parameter documents (they parse `Format` and refuse `parquet` with a 422).
        body (SiteLimitsBody): The body of a POST: the site's own relation (Table 2-1 without it).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ProblemBody | SiteLimitsDoc]
     """


    kwargs = _get_kwargs(
        name=name,
body=body,
revision=revision,
directions=directions,
waves_offset_deg=waves_offset_deg,
current_offset_deg=current_offset_deg,
failures=failures,
dynamic_factor=dynamic_factor,
edition=edition,
fx_n=fx_n,
fy_n=fy_n,
mz_nm=mz_nm,
axes=axes,
format_=format_,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    name: str,
    *,
    client: AuthenticatedClient,
    body: SiteLimitsBody,
    revision: int | Unset = UNSET,
    directions: str | Unset = UNSET,
    waves_offset_deg: float | Unset = UNSET,
    current_offset_deg: float | Unset = UNSET,
    failures: bool | Unset = UNSET,
    dynamic_factor: float | Unset = UNSET,
    edition: Edition | Unset = UNSET,
    fx_n: float | Unset = UNSET,
    fy_n: float | Unset = UNSET,
    mz_nm: float | Unset = UNSET,
    axes: Axes | Unset = UNSET,
    format_: TableFormat | Unset = UNSET,

) -> ProblemBody | SiteLimitsDoc | None:
    """ 
    Args:
        name (str):
        revision (int | Unset):
        directions (str | Unset):
        waves_offset_deg (float | Unset):
        current_offset_deg (float | Unset):
        failures (bool | Unset):
        dynamic_factor (float | Unset):
        edition (Edition | Unset): Which text of DNV-ST-0111 a computation follows where the
            editions differ (cycloidal eta1,
            permanent-magnet eta_M, ventilation, skeg interaction, the total thrust loss).
        fx_n (float | Unset):
        fy_n (float | Unset):
        mz_nm (float | Unset):
        axes (Axes | Unset): The axes an external force is given in.
        format_ (TableFormat | Unset): The `format` of the endpoints that answer JSON (the
            default) or CSV, and no Parquet: the
            schema their parameter documents (they parse `Format` and refuse `parquet` with a 422).
        body (SiteLimitsBody): The body of a POST: the site's own relation (Table 2-1 without it).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ProblemBody | SiteLimitsDoc
     """


    return sync_detailed(
        name=name,
client=client,
body=body,
revision=revision,
directions=directions,
waves_offset_deg=waves_offset_deg,
current_offset_deg=current_offset_deg,
failures=failures,
dynamic_factor=dynamic_factor,
edition=edition,
fx_n=fx_n,
fy_n=fy_n,
mz_nm=mz_nm,
axes=axes,
format_=format_,

    ).parsed

async def asyncio_detailed(
    name: str,
    *,
    client: AuthenticatedClient,
    body: SiteLimitsBody,
    revision: int | Unset = UNSET,
    directions: str | Unset = UNSET,
    waves_offset_deg: float | Unset = UNSET,
    current_offset_deg: float | Unset = UNSET,
    failures: bool | Unset = UNSET,
    dynamic_factor: float | Unset = UNSET,
    edition: Edition | Unset = UNSET,
    fx_n: float | Unset = UNSET,
    fy_n: float | Unset = UNSET,
    mz_nm: float | Unset = UNSET,
    axes: Axes | Unset = UNSET,
    format_: TableFormat | Unset = UNSET,

) -> Response[ProblemBody | SiteLimitsDoc]:
    """ 
    Args:
        name (str):
        revision (int | Unset):
        directions (str | Unset):
        waves_offset_deg (float | Unset):
        current_offset_deg (float | Unset):
        failures (bool | Unset):
        dynamic_factor (float | Unset):
        edition (Edition | Unset): Which text of DNV-ST-0111 a computation follows where the
            editions differ (cycloidal eta1,
            permanent-magnet eta_M, ventilation, skeg interaction, the total thrust loss).
        fx_n (float | Unset):
        fy_n (float | Unset):
        mz_nm (float | Unset):
        axes (Axes | Unset): The axes an external force is given in.
        format_ (TableFormat | Unset): The `format` of the endpoints that answer JSON (the
            default) or CSV, and no Parquet: the
            schema their parameter documents (they parse `Format` and refuse `parquet` with a 422).
        body (SiteLimitsBody): The body of a POST: the site's own relation (Table 2-1 without it).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ProblemBody | SiteLimitsDoc]
     """


    kwargs = _get_kwargs(
        name=name,
body=body,
revision=revision,
directions=directions,
waves_offset_deg=waves_offset_deg,
current_offset_deg=current_offset_deg,
failures=failures,
dynamic_factor=dynamic_factor,
edition=edition,
fx_n=fx_n,
fy_n=fy_n,
mz_nm=mz_nm,
axes=axes,
format_=format_,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    name: str,
    *,
    client: AuthenticatedClient,
    body: SiteLimitsBody,
    revision: int | Unset = UNSET,
    directions: str | Unset = UNSET,
    waves_offset_deg: float | Unset = UNSET,
    current_offset_deg: float | Unset = UNSET,
    failures: bool | Unset = UNSET,
    dynamic_factor: float | Unset = UNSET,
    edition: Edition | Unset = UNSET,
    fx_n: float | Unset = UNSET,
    fy_n: float | Unset = UNSET,
    mz_nm: float | Unset = UNSET,
    axes: Axes | Unset = UNSET,
    format_: TableFormat | Unset = UNSET,

) -> ProblemBody | SiteLimitsDoc | None:
    """ 
    Args:
        name (str):
        revision (int | Unset):
        directions (str | Unset):
        waves_offset_deg (float | Unset):
        current_offset_deg (float | Unset):
        failures (bool | Unset):
        dynamic_factor (float | Unset):
        edition (Edition | Unset): Which text of DNV-ST-0111 a computation follows where the
            editions differ (cycloidal eta1,
            permanent-magnet eta_M, ventilation, skeg interaction, the total thrust loss).
        fx_n (float | Unset):
        fy_n (float | Unset):
        mz_nm (float | Unset):
        axes (Axes | Unset): The axes an external force is given in.
        format_ (TableFormat | Unset): The `format` of the endpoints that answer JSON (the
            default) or CSV, and no Parquet: the
            schema their parameter documents (they parse `Format` and refuse `parquet` with a 422).
        body (SiteLimitsBody): The body of a POST: the site's own relation (Table 2-1 without it).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ProblemBody | SiteLimitsDoc
     """


    return (await asyncio_detailed(
        name=name,
client=client,
body=body,
revision=revision,
directions=directions,
waves_offset_deg=waves_offset_deg,
current_offset_deg=current_offset_deg,
failures=failures,
dynamic_factor=dynamic_factor,
edition=edition,
fx_n=fx_n,
fy_n=fy_n,
mz_nm=mz_nm,
axes=axes,
format_=format_,

    )).parsed
