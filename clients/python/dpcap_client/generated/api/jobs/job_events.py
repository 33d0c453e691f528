from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.job_event import JobEvent
from ...models.problem_body import ProblemBody
from typing import cast



def _get_kwargs(
    id: int,

) -> dict[str, Any]:
    

    

    

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/jobs/{id}/events".format(id=quote(str(id), safe=""),),
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> JobEvent | ProblemBody | None:
    if response.status_code == 200:
        response_200 = JobEvent.from_dict(response.text)



        return response_200

    if response.status_code == 400:
        response_400 = ProblemBody.from_dict(response.json())



        return response_400

    if response.status_code == 404:
        response_404 = ProblemBody.from_dict(response.json())



        return response_404

    if response.status_code == 500:
        response_500 = ProblemBody.from_dict(response.json())



        return response_500

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[JobEvent | ProblemBody]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    id: int,
    *,
    client: AuthenticatedClient | Client,

) -> Response[JobEvent | ProblemBody]:
    """ Server-sent events of a job: `progress` (the job document) whenever the count of finished cases
    or the status changes (at most every 100 ms), then one `end` event as soon as the job has
    ended. Streams wake on the coordinator's commits, and end on shutdown.

    Args:
        id (int):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[JobEvent | ProblemBody]
     """


    kwargs = _get_kwargs(
        id=id,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    id: int,
    *,
    client: AuthenticatedClient | Client,

) -> JobEvent | ProblemBody | None:
    """ Server-sent events of a job: `progress` (the job document) whenever the count of finished cases
    or the status changes (at most every 100 ms), then one `end` event as soon as the job has
    ended. Streams wake on the coordinator's commits, and end on shutdown.

    Args:
        id (int):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        JobEvent | ProblemBody
     """


    return sync_detailed(
        id=id,
client=client,

    ).parsed

async def asyncio_detailed(
    id: int,
    *,
    client: AuthenticatedClient | Client,

) -> Response[JobEvent | ProblemBody]:
    """ Server-sent events of a job: `progress` (the job document) whenever the count of finished cases
    or the status changes (at most every 100 ms), then one `end` event as soon as the job has
    ended. Streams wake on the coordinator's commits, and end on shutdown.

    Args:
        id (int):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[JobEvent | ProblemBody]
     """


    kwargs = _get_kwargs(
        id=id,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    id: int,
    *,
    client: AuthenticatedClient | Client,

) -> JobEvent | ProblemBody | None:
    """ Server-sent events of a job: `progress` (the job document) whenever the count of finished cases
    or the status changes (at most every 100 ms), then one `end` event as soon as the job has
    ended. Streams wake on the coordinator's commits, and end on shutdown.

    Args:
        id (int):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        JobEvent | ProblemBody
     """


    return (await asyncio_detailed(
        id=id,
client=client,

    )).parsed
