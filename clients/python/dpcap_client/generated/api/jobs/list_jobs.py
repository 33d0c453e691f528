from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.job_doc import JobDoc
from ...models.job_status import JobStatus
from ...models.problem_body import ProblemBody
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    *,
    vessel: str | Unset = UNSET,
    status: JobStatus | Unset = UNSET,

) -> dict[str, Any]:
    

    

    params: dict[str, Any] = {}

    params["vessel"] = vessel

    json_status: str | Unset = UNSET
    if not isinstance(status, Unset):
        json_status = status.value

    params["status"] = json_status


    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}


    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/jobs",
        "params": params,
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> ProblemBody | list[JobDoc] | None:
    if response.status_code == 200:
        response_200 = []
        _response_200 = response.json()
        for response_200_item_data in (_response_200):
            response_200_item = JobDoc.from_dict(response_200_item_data)



            response_200.append(response_200_item)

        return response_200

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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[ProblemBody | list[JobDoc]]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    vessel: str | Unset = UNSET,
    status: JobStatus | Unset = UNSET,

) -> Response[ProblemBody | list[JobDoc]]:
    """ 
    Args:
        vessel (str | Unset):
        status (JobStatus | Unset): Where a job is in its life.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ProblemBody | list[JobDoc]]
     """


    kwargs = _get_kwargs(
        vessel=vessel,
status=status,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    *,
    client: AuthenticatedClient | Client,
    vessel: str | Unset = UNSET,
    status: JobStatus | Unset = UNSET,

) -> ProblemBody | list[JobDoc] | None:
    """ 
    Args:
        vessel (str | Unset):
        status (JobStatus | Unset): Where a job is in its life.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ProblemBody | list[JobDoc]
     """


    return sync_detailed(
        client=client,
vessel=vessel,
status=status,

    ).parsed

async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    vessel: str | Unset = UNSET,
    status: JobStatus | Unset = UNSET,

) -> Response[ProblemBody | list[JobDoc]]:
    """ 
    Args:
        vessel (str | Unset):
        status (JobStatus | Unset): Where a job is in its life.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ProblemBody | list[JobDoc]]
     """


    kwargs = _get_kwargs(
        vessel=vessel,
status=status,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    vessel: str | Unset = UNSET,
    status: JobStatus | Unset = UNSET,

) -> ProblemBody | list[JobDoc] | None:
    """ 
    Args:
        vessel (str | Unset):
        status (JobStatus | Unset): Where a job is in its life.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ProblemBody | list[JobDoc]
     """


    return (await asyncio_detailed(
        client=client,
vessel=vessel,
status=status,

    )).parsed
