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
from ...models.utilisation_doc import UtilisationDoc
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    name: str,
    *,
    revision: int | Unset = UNSET,
    wind_mps: float | Unset = UNSET,
    wind_from_deg: float | Unset = UNSET,
    hs_m: float | Unset = UNSET,
    tp_s: float | Unset = UNSET,
    waves_from_deg: float | Unset = UNSET,
    current_mps: float | Unset = UNSET,
    current_from_deg: float | Unset = UNSET,
    fx_n: float | Unset = UNSET,
    fy_n: float | Unset = UNSET,
    mz_nm: float | Unset = UNSET,
    axes: Axes | Unset = UNSET,
    headings: str | Unset = UNSET,
    failures: bool | Unset = UNSET,
    utilisation_limit: float | Unset = UNSET,
    dynamic_factor: float | Unset = UNSET,
    edition: Edition | Unset = UNSET,

) -> dict[str, Any]:
    

    

    params: dict[str, Any] = {}

    params["revision"] = revision

    params["wind_mps"] = wind_mps

    params["wind_from_deg"] = wind_from_deg

    params["hs_m"] = hs_m

    params["tp_s"] = tp_s

    params["waves_from_deg"] = waves_from_deg

    params["current_mps"] = current_mps

    params["current_from_deg"] = current_from_deg

    params["fx_n"] = fx_n

    params["fy_n"] = fy_n

    params["mz_nm"] = mz_nm

    json_axes: str | Unset = UNSET
    if not isinstance(axes, Unset):
        json_axes = axes.value

    params["axes"] = json_axes

    params["headings"] = headings

    params["failures"] = failures

    params["utilisation_limit"] = utilisation_limit

    params["dynamic_factor"] = dynamic_factor

    json_edition: str | Unset = UNSET
    if not isinstance(edition, Unset):
        json_edition = edition.value

    params["edition"] = json_edition


    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}


    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/vessels/{name}/utilisation".format(name=quote(str(name), safe=""),),
        "params": params,
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> ProblemBody | UtilisationDoc | None:
    if response.status_code == 200:
        response_200 = UtilisationDoc.from_dict(response.json())



        return response_200

    if response.status_code == 400:
        response_400 = ProblemBody.from_dict(response.json())



        return response_400

    if response.status_code == 404:
        response_404 = ProblemBody.from_dict(response.json())



        return response_404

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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[ProblemBody | UtilisationDoc]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    name: str,
    *,
    client: AuthenticatedClient | Client,
    revision: int | Unset = UNSET,
    wind_mps: float | Unset = UNSET,
    wind_from_deg: float | Unset = UNSET,
    hs_m: float | Unset = UNSET,
    tp_s: float | Unset = UNSET,
    waves_from_deg: float | Unset = UNSET,
    current_mps: float | Unset = UNSET,
    current_from_deg: float | Unset = UNSET,
    fx_n: float | Unset = UNSET,
    fy_n: float | Unset = UNSET,
    mz_nm: float | Unset = UNSET,
    axes: Axes | Unset = UNSET,
    headings: str | Unset = UNSET,
    failures: bool | Unset = UNSET,
    utilisation_limit: float | Unset = UNSET,
    dynamic_factor: float | Unset = UNSET,
    edition: Edition | Unset = UNSET,

) -> Response[ProblemBody | UtilisationDoc]:
    """ 
    Args:
        name (str):
        revision (int | Unset):
        wind_mps (float | Unset):
        wind_from_deg (float | Unset):
        hs_m (float | Unset):
        tp_s (float | Unset):
        waves_from_deg (float | Unset):
        current_mps (float | Unset):
        current_from_deg (float | Unset):
        fx_n (float | Unset):
        fy_n (float | Unset):
        mz_nm (float | Unset):
        axes (Axes | Unset): The axes an external force is given in.
        headings (str | Unset):
        failures (bool | Unset):
        utilisation_limit (float | Unset):
        dynamic_factor (float | Unset):
        edition (Edition | Unset): Which text of DNV-ST-0111 a computation follows where the
            editions differ (cycloidal eta1,
            permanent-magnet eta_M, ventilation, skeg interaction, the total thrust loss).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ProblemBody | UtilisationDoc]
     """


    kwargs = _get_kwargs(
        name=name,
revision=revision,
wind_mps=wind_mps,
wind_from_deg=wind_from_deg,
hs_m=hs_m,
tp_s=tp_s,
waves_from_deg=waves_from_deg,
current_mps=current_mps,
current_from_deg=current_from_deg,
fx_n=fx_n,
fy_n=fy_n,
mz_nm=mz_nm,
axes=axes,
headings=headings,
failures=failures,
utilisation_limit=utilisation_limit,
dynamic_factor=dynamic_factor,
edition=edition,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    name: str,
    *,
    client: AuthenticatedClient | Client,
    revision: int | Unset = UNSET,
    wind_mps: float | Unset = UNSET,
    wind_from_deg: float | Unset = UNSET,
    hs_m: float | Unset = UNSET,
    tp_s: float | Unset = UNSET,
    waves_from_deg: float | Unset = UNSET,
    current_mps: float | Unset = UNSET,
    current_from_deg: float | Unset = UNSET,
    fx_n: float | Unset = UNSET,
    fy_n: float | Unset = UNSET,
    mz_nm: float | Unset = UNSET,
    axes: Axes | Unset = UNSET,
    headings: str | Unset = UNSET,
    failures: bool | Unset = UNSET,
    utilisation_limit: float | Unset = UNSET,
    dynamic_factor: float | Unset = UNSET,
    edition: Edition | Unset = UNSET,

) -> ProblemBody | UtilisationDoc | None:
    """ 
    Args:
        name (str):
        revision (int | Unset):
        wind_mps (float | Unset):
        wind_from_deg (float | Unset):
        hs_m (float | Unset):
        tp_s (float | Unset):
        waves_from_deg (float | Unset):
        current_mps (float | Unset):
        current_from_deg (float | Unset):
        fx_n (float | Unset):
        fy_n (float | Unset):
        mz_nm (float | Unset):
        axes (Axes | Unset): The axes an external force is given in.
        headings (str | Unset):
        failures (bool | Unset):
        utilisation_limit (float | Unset):
        dynamic_factor (float | Unset):
        edition (Edition | Unset): Which text of DNV-ST-0111 a computation follows where the
            editions differ (cycloidal eta1,
            permanent-magnet eta_M, ventilation, skeg interaction, the total thrust loss).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ProblemBody | UtilisationDoc
     """


    return sync_detailed(
        name=name,
client=client,
revision=revision,
wind_mps=wind_mps,
wind_from_deg=wind_from_deg,
hs_m=hs_m,
tp_s=tp_s,
waves_from_deg=waves_from_deg,
current_mps=current_mps,
current_from_deg=current_from_deg,
fx_n=fx_n,
fy_n=fy_n,
mz_nm=mz_nm,
axes=axes,
headings=headings,
failures=failures,
utilisation_limit=utilisation_limit,
dynamic_factor=dynamic_factor,
edition=edition,

    ).parsed

async def asyncio_detailed(
    name: str,
    *,
    client: AuthenticatedClient | Client,
    revision: int | Unset = UNSET,
    wind_mps: float | Unset = UNSET,
    wind_from_deg: float | Unset = UNSET,
    hs_m: float | Unset = UNSET,
    tp_s: float | Unset = UNSET,
    waves_from_deg: float | Unset = UNSET,
    current_mps: float | Unset = UNSET,
    current_from_deg: float | Unset = UNSET,
    fx_n: float | Unset = UNSET,
    fy_n: float | Unset = UNSET,
    mz_nm: float | Unset = UNSET,
    axes: Axes | Unset = UNSET,
    headings: str | Unset = UNSET,
    failures: bool | Unset = UNSET,
    utilisation_limit: float | Unset = UNSET,
    dynamic_factor: float | Unset = UNSET,
    edition: Edition | Unset = UNSET,

) -> Response[ProblemBody | UtilisationDoc]:
    """ 
    Args:
        name (str):
        revision (int | Unset):
        wind_mps (float | Unset):
        wind_from_deg (float | Unset):
        hs_m (float | Unset):
        tp_s (float | Unset):
        waves_from_deg (float | Unset):
        current_mps (float | Unset):
        current_from_deg (float | Unset):
        fx_n (float | Unset):
        fy_n (float | Unset):
        mz_nm (float | Unset):
        axes (Axes | Unset): The axes an external force is given in.
        headings (str | Unset):
        failures (bool | Unset):
        utilisation_limit (float | Unset):
        dynamic_factor (float | Unset):
        edition (Edition | Unset): Which text of DNV-ST-0111 a computation follows where the
            editions differ (cycloidal eta1,
            permanent-magnet eta_M, ventilation, skeg interaction, the total thrust loss).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ProblemBody | UtilisationDoc]
     """


    kwargs = _get_kwargs(
        name=name,
revision=revision,
wind_mps=wind_mps,
wind_from_deg=wind_from_deg,
hs_m=hs_m,
tp_s=tp_s,
waves_from_deg=waves_from_deg,
current_mps=current_mps,
current_from_deg=current_from_deg,
fx_n=fx_n,
fy_n=fy_n,
mz_nm=mz_nm,
axes=axes,
headings=headings,
failures=failures,
utilisation_limit=utilisation_limit,
dynamic_factor=dynamic_factor,
edition=edition,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    name: str,
    *,
    client: AuthenticatedClient | Client,
    revision: int | Unset = UNSET,
    wind_mps: float | Unset = UNSET,
    wind_from_deg: float | Unset = UNSET,
    hs_m: float | Unset = UNSET,
    tp_s: float | Unset = UNSET,
    waves_from_deg: float | Unset = UNSET,
    current_mps: float | Unset = UNSET,
    current_from_deg: float | Unset = UNSET,
    fx_n: float | Unset = UNSET,
    fy_n: float | Unset = UNSET,
    mz_nm: float | Unset = UNSET,
    axes: Axes | Unset = UNSET,
    headings: str | Unset = UNSET,
    failures: bool | Unset = UNSET,
    utilisation_limit: float | Unset = UNSET,
    dynamic_factor: float | Unset = UNSET,
    edition: Edition | Unset = UNSET,

) -> ProblemBody | UtilisationDoc | None:
    """ 
    Args:
        name (str):
        revision (int | Unset):
        wind_mps (float | Unset):
        wind_from_deg (float | Unset):
        hs_m (float | Unset):
        tp_s (float | Unset):
        waves_from_deg (float | Unset):
        current_mps (float | Unset):
        current_from_deg (float | Unset):
        fx_n (float | Unset):
        fy_n (float | Unset):
        mz_nm (float | Unset):
        axes (Axes | Unset): The axes an external force is given in.
        headings (str | Unset):
        failures (bool | Unset):
        utilisation_limit (float | Unset):
        dynamic_factor (float | Unset):
        edition (Edition | Unset): Which text of DNV-ST-0111 a computation follows where the
            editions differ (cycloidal eta1,
            permanent-magnet eta_M, ventilation, skeg interaction, the total thrust loss).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ProblemBody | UtilisationDoc
     """


    return (await asyncio_detailed(
        name=name,
client=client,
revision=revision,
wind_mps=wind_mps,
wind_from_deg=wind_from_deg,
hs_m=hs_m,
tp_s=tp_s,
waves_from_deg=waves_from_deg,
current_mps=current_mps,
current_from_deg=current_from_deg,
fx_n=fx_n,
fy_n=fy_n,
mz_nm=mz_nm,
axes=axes,
headings=headings,
failures=failures,
utilisation_limit=utilisation_limit,
dynamic_factor=dynamic_factor,
edition=edition,

    )).parsed
