from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.job_accepted import JobAccepted
from ...models.problem_body import ProblemBody
from ...models.rerun_body import RerunBody
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    id: int,
    *,
    body: None | RerunBody | Unset = UNSET,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}


    

    

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/api/v1/jobs/{id}/rerun".format(id=quote(str(id), safe=""),),
    }

    
    if isinstance(body, RerunBody):
        _kwargs["json"] = body.to_dict()
    else:
        _kwargs["json"] = body

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> JobAccepted | ProblemBody | None:
    if response.status_code == 202:
        response_202 = JobAccepted.from_dict(response.json())



        return response_202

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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[JobAccepted | ProblemBody]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    id: int,
    *,
    client: AuthenticatedClient,
    body: None | RerunBody | Unset = UNSET,

) -> Response[JobAccepted | ProblemBody]:
    """ The same job on another revision of its vessel (default: the newest). Cases whose inputs are
    unchanged reuse their results; the answer counts them (`reused`, `recomputed`).

    Args:
        id (int):
        body (None | RerunBody | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[JobAccepted | ProblemBody]
     """


    kwargs = _get_kwargs(
        id=id,
body=body,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    id: int,
    *,
    client: AuthenticatedClient,
    body: None | RerunBody | Unset = UNSET,

) -> JobAccepted | ProblemBody | None:
    """ The same job on another revision of its vessel (default: the newest). Cases whose inputs are
    unchanged reuse their results; the answer counts them (`reused`, `recomputed`).

    Args:
        id (int):
        body (None | RerunBody | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        JobAccepted | ProblemBody
     """


    return sync_detailed(
        id=id,
client=client,
body=body,

    ).parsed

async def asyncio_detailed(
    id: int,
    *,
    client: AuthenticatedClient,
    body: None | RerunBody | Unset = UNSET,

) -> Response[JobAccepted | ProblemBody]:
    """ The same job on another revision of its vessel (default: the newest). Cases whose inputs are
    unchanged reuse their results; the answer counts them (`reused`, `recomputed`).

    Args:
        id (int):
        body (None | RerunBody | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[JobAccepted | ProblemBody]
     """


    kwargs = _get_kwargs(
        id=id,
body=body,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    id: int,
    *,
    client: AuthenticatedClient,
    body: None | RerunBody | Unset = UNSET,

) -> JobAccepted | ProblemBody | None:
    """ The same job on another revision of its vessel (default: the newest). Cases whose inputs are
    unchanged reuse their results; the answer counts them (`reused`, `recomputed`).

    Args:
        id (int):
        body (None | RerunBody | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        JobAccepted | ProblemBody
     """


    return (await asyncio_detailed(
        id=id,
client=client,
body=body,

    )).parsed
