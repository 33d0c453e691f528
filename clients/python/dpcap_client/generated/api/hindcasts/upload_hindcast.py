from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.convention_choice import ConventionChoice
from ...models.hindcast_doc import HindcastDoc
from ...models.problem_body import ProblemBody
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    *,
    body: str,
    name: str | Unset = UNSET,
    columns: str | Unset = UNSET,
    wind_convention: ConventionChoice | Unset = UNSET,
    wave_convention: ConventionChoice | Unset = UNSET,
    current_convention: ConventionChoice | Unset = UNSET,
    current: str | Unset = UNSET,
    skip_gaps: bool | Unset = UNSET,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}


    

    params: dict[str, Any] = {}

    params["name"] = name

    params["columns"] = columns

    json_wind_convention: str | Unset = UNSET
    if not isinstance(wind_convention, Unset):
        json_wind_convention = wind_convention.value

    params["wind_convention"] = json_wind_convention

    json_wave_convention: str | Unset = UNSET
    if not isinstance(wave_convention, Unset):
        json_wave_convention = wave_convention.value

    params["wave_convention"] = json_wave_convention

    json_current_convention: str | Unset = UNSET
    if not isinstance(current_convention, Unset):
        json_current_convention = current_convention.value

    params["current_convention"] = json_current_convention

    params["current"] = current

    params["skip_gaps"] = skip_gaps


    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}


    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/api/v1/hindcasts",
        "params": params,
    }

    _kwargs["content"] = body.payload
    headers["Content-Type"] = "text/csv"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> HindcastDoc | ProblemBody | None:
    if response.status_code == 200:
        response_200 = HindcastDoc.from_dict(response.json())



        return response_200

    if response.status_code == 201:
        response_201 = HindcastDoc.from_dict(response.json())



        return response_201

    if response.status_code == 400:
        response_400 = ProblemBody.from_dict(response.json())



        return response_400

    if response.status_code == 401:
        response_401 = ProblemBody.from_dict(response.json())



        return response_401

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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[HindcastDoc | ProblemBody]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient,
    body: str,
    name: str | Unset = UNSET,
    columns: str | Unset = UNSET,
    wind_convention: ConventionChoice | Unset = UNSET,
    wave_convention: ConventionChoice | Unset = UNSET,
    current_convention: ConventionChoice | Unset = UNSET,
    current: str | Unset = UNSET,
    skip_gaps: bool | Unset = UNSET,

) -> Response[HindcastDoc | ProblemBody]:
    """ 
    Args:
        name (str | Unset):
        columns (str | Unset):
        wind_convention (ConventionChoice | Unset): How a caller asks for a column's convention:
            as the file says (`auto`: FROM, unless its
            comment lines name a product that writes towards, [`FileConventions::of`]), or either one.
        wave_convention (ConventionChoice | Unset): How a caller asks for a column's convention:
            as the file says (`auto`: FROM, unless its
            comment lines name a product that writes towards, [`FileConventions::of`]), or either one.
        current_convention (ConventionChoice | Unset): How a caller asks for a column's
            convention: as the file says (`auto`: FROM, unless its
            comment lines name a product that writes towards, [`FileConventions::of`]), or either one.
        current (str | Unset):
        skip_gaps (bool | Unset):
        body (str):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[HindcastDoc | ProblemBody]
     """


    kwargs = _get_kwargs(
        body=body,
name=name,
columns=columns,
wind_convention=wind_convention,
wave_convention=wave_convention,
current_convention=current_convention,
current=current,
skip_gaps=skip_gaps,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    *,
    client: AuthenticatedClient,
    body: str,
    name: str | Unset = UNSET,
    columns: str | Unset = UNSET,
    wind_convention: ConventionChoice | Unset = UNSET,
    wave_convention: ConventionChoice | Unset = UNSET,
    current_convention: ConventionChoice | Unset = UNSET,
    current: str | Unset = UNSET,
    skip_gaps: bool | Unset = UNSET,

) -> HindcastDoc | ProblemBody | None:
    """ 
    Args:
        name (str | Unset):
        columns (str | Unset):
        wind_convention (ConventionChoice | Unset): How a caller asks for a column's convention:
            as the file says (`auto`: FROM, unless its
            comment lines name a product that writes towards, [`FileConventions::of`]), or either one.
        wave_convention (ConventionChoice | Unset): How a caller asks for a column's convention:
            as the file says (`auto`: FROM, unless its
            comment lines name a product that writes towards, [`FileConventions::of`]), or either one.
        current_convention (ConventionChoice | Unset): How a caller asks for a column's
            convention: as the file says (`auto`: FROM, unless its
            comment lines name a product that writes towards, [`FileConventions::of`]), or either one.
        current (str | Unset):
        skip_gaps (bool | Unset):
        body (str):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        HindcastDoc | ProblemBody
     """


    return sync_detailed(
        client=client,
body=body,
name=name,
columns=columns,
wind_convention=wind_convention,
wave_convention=wave_convention,
current_convention=current_convention,
current=current,
skip_gaps=skip_gaps,

    ).parsed

async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    body: str,
    name: str | Unset = UNSET,
    columns: str | Unset = UNSET,
    wind_convention: ConventionChoice | Unset = UNSET,
    wave_convention: ConventionChoice | Unset = UNSET,
    current_convention: ConventionChoice | Unset = UNSET,
    current: str | Unset = UNSET,
    skip_gaps: bool | Unset = UNSET,

) -> Response[HindcastDoc | ProblemBody]:
    """ 
    Args:
        name (str | Unset):
        columns (str | Unset):
        wind_convention (ConventionChoice | Unset): How a caller asks for a column's convention:
            as the file says (`auto`: FROM, unless its
            comment lines name a product that writes towards, [`FileConventions::of`]), or either one.
        wave_convention (ConventionChoice | Unset): How a caller asks for a column's convention:
            as the file says (`auto`: FROM, unless its
            comment lines name a product that writes towards, [`FileConventions::of`]), or either one.
        current_convention (ConventionChoice | Unset): How a caller asks for a column's
            convention: as the file says (`auto`: FROM, unless its
            comment lines name a product that writes towards, [`FileConventions::of`]), or either one.
        current (str | Unset):
        skip_gaps (bool | Unset):
        body (str):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[HindcastDoc | ProblemBody]
     """


    kwargs = _get_kwargs(
        body=body,
name=name,
columns=columns,
wind_convention=wind_convention,
wave_convention=wave_convention,
current_convention=current_convention,
current=current,
skip_gaps=skip_gaps,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    *,
    client: AuthenticatedClient,
    body: str,
    name: str | Unset = UNSET,
    columns: str | Unset = UNSET,
    wind_convention: ConventionChoice | Unset = UNSET,
    wave_convention: ConventionChoice | Unset = UNSET,
    current_convention: ConventionChoice | Unset = UNSET,
    current: str | Unset = UNSET,
    skip_gaps: bool | Unset = UNSET,

) -> HindcastDoc | ProblemBody | None:
    """ 
    Args:
        name (str | Unset):
        columns (str | Unset):
        wind_convention (ConventionChoice | Unset): How a caller asks for a column's convention:
            as the file says (`auto`: FROM, unless its
            comment lines name a product that writes towards, [`FileConventions::of`]), or either one.
        wave_convention (ConventionChoice | Unset): How a caller asks for a column's convention:
            as the file says (`auto`: FROM, unless its
            comment lines name a product that writes towards, [`FileConventions::of`]), or either one.
        current_convention (ConventionChoice | Unset): How a caller asks for a column's
            convention: as the file says (`auto`: FROM, unless its
            comment lines name a product that writes towards, [`FileConventions::of`]), or either one.
        current (str | Unset):
        skip_gaps (bool | Unset):
        body (str):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        HindcastDoc | ProblemBody
     """


    return (await asyncio_detailed(
        client=client,
body=body,
name=name,
columns=columns,
wind_convention=wind_convention,
wave_convention=wave_convention,
current_convention=current_convention,
current=current,
skip_gaps=skip_gaps,

    )).parsed
