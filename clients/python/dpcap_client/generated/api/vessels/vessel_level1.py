from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.edition import Edition
from ...models.level_1_format import Level1Format
from ...models.level_1_report import Level1Report
from ...models.problem_body import ProblemBody
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    name: str,
    *,
    revision: int | Unset = UNSET,
    edition: Edition | Unset = UNSET,
    directions: str | Unset = UNSET,
    format_: Level1Format | Unset = UNSET,
    if_none_match: None | str | Unset = UNSET,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(if_none_match, Unset):
        headers["If-None-Match"] = if_none_match



    

    params: dict[str, Any] = {}

    params["revision"] = revision

    json_edition: str | Unset = UNSET
    if not isinstance(edition, Unset):
        json_edition = edition.value

    params["edition"] = json_edition

    params["directions"] = directions

    json_format_: str | Unset = UNSET
    if not isinstance(format_, Unset):
        json_format_ = format_.value

    params["format"] = json_format_


    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}


    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/vessels/{name}/level1".format(name=quote(str(name), safe=""),),
        "params": params,
    }


    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Any | Level1Report | ProblemBody | None:
    if response.status_code == 200:
        response_200 = Level1Report.from_dict(response.json())



        return response_200

    if response.status_code == 304:
        response_304 = cast(Any, None)
        return response_304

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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Any | Level1Report | ProblemBody]:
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
    edition: Edition | Unset = UNSET,
    directions: str | Unset = UNSET,
    format_: Level1Format | Unset = UNSET,
    if_none_match: None | str | Unset = UNSET,

) -> Response[Any | Level1Report | ProblemBody]:
    """ 
    Args:
        name (str):
        revision (int | Unset):
        edition (Edition | Unset): Which text of DNV-ST-0111 a computation follows where the
            editions differ (cycloidal eta1,
            permanent-magnet eta_M, ventilation, skeg interaction, the total thrust loss).
        directions (str | Unset):
        format_ (Level1Format | Unset): JSON (the default), CSV (one row per direction) or the
            HTML report.
        if_none_match (None | str | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | Level1Report | ProblemBody]
     """


    kwargs = _get_kwargs(
        name=name,
revision=revision,
edition=edition,
directions=directions,
format_=format_,
if_none_match=if_none_match,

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
    edition: Edition | Unset = UNSET,
    directions: str | Unset = UNSET,
    format_: Level1Format | Unset = UNSET,
    if_none_match: None | str | Unset = UNSET,

) -> Any | Level1Report | ProblemBody | None:
    """ 
    Args:
        name (str):
        revision (int | Unset):
        edition (Edition | Unset): Which text of DNV-ST-0111 a computation follows where the
            editions differ (cycloidal eta1,
            permanent-magnet eta_M, ventilation, skeg interaction, the total thrust loss).
        directions (str | Unset):
        format_ (Level1Format | Unset): JSON (the default), CSV (one row per direction) or the
            HTML report.
        if_none_match (None | str | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | Level1Report | ProblemBody
     """


    return sync_detailed(
        name=name,
client=client,
revision=revision,
edition=edition,
directions=directions,
format_=format_,
if_none_match=if_none_match,

    ).parsed

async def asyncio_detailed(
    name: str,
    *,
    client: AuthenticatedClient | Client,
    revision: int | Unset = UNSET,
    edition: Edition | Unset = UNSET,
    directions: str | Unset = UNSET,
    format_: Level1Format | Unset = UNSET,
    if_none_match: None | str | Unset = UNSET,

) -> Response[Any | Level1Report | ProblemBody]:
    """ 
    Args:
        name (str):
        revision (int | Unset):
        edition (Edition | Unset): Which text of DNV-ST-0111 a computation follows where the
            editions differ (cycloidal eta1,
            permanent-magnet eta_M, ventilation, skeg interaction, the total thrust loss).
        directions (str | Unset):
        format_ (Level1Format | Unset): JSON (the default), CSV (one row per direction) or the
            HTML report.
        if_none_match (None | str | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | Level1Report | ProblemBody]
     """


    kwargs = _get_kwargs(
        name=name,
revision=revision,
edition=edition,
directions=directions,
format_=format_,
if_none_match=if_none_match,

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
    edition: Edition | Unset = UNSET,
    directions: str | Unset = UNSET,
    format_: Level1Format | Unset = UNSET,
    if_none_match: None | str | Unset = UNSET,

) -> Any | Level1Report | ProblemBody | None:
    """ 
    Args:
        name (str):
        revision (int | Unset):
        edition (Edition | Unset): Which text of DNV-ST-0111 a computation follows where the
            editions differ (cycloidal eta1,
            permanent-magnet eta_M, ventilation, skeg interaction, the total thrust loss).
        directions (str | Unset):
        format_ (Level1Format | Unset): JSON (the default), CSV (one row per direction) or the
            HTML report.
        if_none_match (None | str | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | Level1Report | ProblemBody
     """


    return (await asyncio_detailed(
        name=name,
client=client,
revision=revision,
edition=edition,
directions=directions,
format_=format_,
if_none_match=if_none_match,

    )).parsed
