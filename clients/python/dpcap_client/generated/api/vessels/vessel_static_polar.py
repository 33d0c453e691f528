from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.problem_body import ProblemBody
from ...models.static_polar_doc import StaticPolarDoc
from ...models.table_format import TableFormat
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    name: str,
    *,
    revision: int | Unset = UNSET,
    directions: str | Unset = UNSET,
    format_: TableFormat | Unset = UNSET,
    current_and_waves: bool | Unset = UNSET,
    dynamic_allowance: float | Unset = UNSET,

) -> dict[str, Any]:
    

    

    params: dict[str, Any] = {}

    params["revision"] = revision

    params["directions"] = directions

    json_format_: str | Unset = UNSET
    if not isinstance(format_, Unset):
        json_format_ = format_.value

    params["format"] = json_format_

    params["current_and_waves"] = current_and_waves

    params["dynamic_allowance"] = dynamic_allowance


    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}


    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/vessels/{name}/static-polar".format(name=quote(str(name), safe=""),),
        "params": params,
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> ProblemBody | StaticPolarDoc | None:
    if response.status_code == 200:
        response_200 = StaticPolarDoc.from_dict(response.json())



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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[ProblemBody | StaticPolarDoc]:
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
    directions: str | Unset = UNSET,
    format_: TableFormat | Unset = UNSET,
    current_and_waves: bool | Unset = UNSET,
    dynamic_allowance: float | Unset = UNSET,

) -> Response[ProblemBody | StaticPolarDoc]:
    """ 
    Args:
        name (str):
        revision (int | Unset):
        directions (str | Unset):
        format_ (TableFormat | Unset): The `format` of the endpoints that answer JSON (the
            default) or CSV, and no Parquet: the
            schema their parameter documents (they parse `Format` and refuse `parquet` with a 422).
        current_and_waves (bool | Unset):
        dynamic_allowance (float | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ProblemBody | StaticPolarDoc]
     """


    kwargs = _get_kwargs(
        name=name,
revision=revision,
directions=directions,
format_=format_,
current_and_waves=current_and_waves,
dynamic_allowance=dynamic_allowance,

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
    directions: str | Unset = UNSET,
    format_: TableFormat | Unset = UNSET,
    current_and_waves: bool | Unset = UNSET,
    dynamic_allowance: float | Unset = UNSET,

) -> ProblemBody | StaticPolarDoc | None:
    """ 
    Args:
        name (str):
        revision (int | Unset):
        directions (str | Unset):
        format_ (TableFormat | Unset): The `format` of the endpoints that answer JSON (the
            default) or CSV, and no Parquet: the
            schema their parameter documents (they parse `Format` and refuse `parquet` with a 422).
        current_and_waves (bool | Unset):
        dynamic_allowance (float | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ProblemBody | StaticPolarDoc
     """


    return sync_detailed(
        name=name,
client=client,
revision=revision,
directions=directions,
format_=format_,
current_and_waves=current_and_waves,
dynamic_allowance=dynamic_allowance,

    ).parsed

async def asyncio_detailed(
    name: str,
    *,
    client: AuthenticatedClient | Client,
    revision: int | Unset = UNSET,
    directions: str | Unset = UNSET,
    format_: TableFormat | Unset = UNSET,
    current_and_waves: bool | Unset = UNSET,
    dynamic_allowance: float | Unset = UNSET,

) -> Response[ProblemBody | StaticPolarDoc]:
    """ 
    Args:
        name (str):
        revision (int | Unset):
        directions (str | Unset):
        format_ (TableFormat | Unset): The `format` of the endpoints that answer JSON (the
            default) or CSV, and no Parquet: the
            schema their parameter documents (they parse `Format` and refuse `parquet` with a 422).
        current_and_waves (bool | Unset):
        dynamic_allowance (float | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ProblemBody | StaticPolarDoc]
     """


    kwargs = _get_kwargs(
        name=name,
revision=revision,
directions=directions,
format_=format_,
current_and_waves=current_and_waves,
dynamic_allowance=dynamic_allowance,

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
    directions: str | Unset = UNSET,
    format_: TableFormat | Unset = UNSET,
    current_and_waves: bool | Unset = UNSET,
    dynamic_allowance: float | Unset = UNSET,

) -> ProblemBody | StaticPolarDoc | None:
    """ 
    Args:
        name (str):
        revision (int | Unset):
        directions (str | Unset):
        format_ (TableFormat | Unset): The `format` of the endpoints that answer JSON (the
            default) or CSV, and no Parquet: the
            schema their parameter documents (they parse `Format` and refuse `parquet` with a 422).
        current_and_waves (bool | Unset):
        dynamic_allowance (float | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ProblemBody | StaticPolarDoc
     """


    return (await asyncio_detailed(
        name=name,
client=client,
revision=revision,
directions=directions,
format_=format_,
current_and_waves=current_and_waves,
dynamic_allowance=dynamic_allowance,

    )).parsed
