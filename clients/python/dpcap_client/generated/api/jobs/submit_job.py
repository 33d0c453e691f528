from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.job_accepted import JobAccepted
from ...models.level_3_request import Level3Request
from ...models.operability_job_request import OperabilityJobRequest
from ...models.problem_body import ProblemBody
from ...models.scenario_request import ScenarioRequest
from ...models.study_request import StudyRequest
from ...models.sweep_request import SweepRequest
from typing import cast



def _get_kwargs(
    *,
    body: Level3Request | OperabilityJobRequest | ScenarioRequest | StudyRequest | SweepRequest,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}


    

    

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/api/v1/jobs",
    }

    
    if isinstance(body, SweepRequest):
        _kwargs["json"] = body.to_dict()
    elif isinstance(body, ScenarioRequest):
        _kwargs["json"] = body.to_dict()
    elif isinstance(body, Level3Request):
        _kwargs["json"] = body.to_dict()
    elif isinstance(body, OperabilityJobRequest):
        _kwargs["json"] = body.to_dict()
    else:
        _kwargs["json"] = body.to_dict()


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
    *,
    client: AuthenticatedClient,
    body: Level3Request | OperabilityJobRequest | ScenarioRequest | StudyRequest | SweepRequest,

) -> Response[JobAccepted | ProblemBody]:
    """ 
    Args:
        body (Level3Request | OperabilityJobRequest | ScenarioRequest | StudyRequest |
            SweepRequest): A job request, by its `kind`.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[JobAccepted | ProblemBody]
     """


    kwargs = _get_kwargs(
        body=body,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    *,
    client: AuthenticatedClient,
    body: Level3Request | OperabilityJobRequest | ScenarioRequest | StudyRequest | SweepRequest,

) -> JobAccepted | ProblemBody | None:
    """ 
    Args:
        body (Level3Request | OperabilityJobRequest | ScenarioRequest | StudyRequest |
            SweepRequest): A job request, by its `kind`.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        JobAccepted | ProblemBody
     """


    return sync_detailed(
        client=client,
body=body,

    ).parsed

async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    body: Level3Request | OperabilityJobRequest | ScenarioRequest | StudyRequest | SweepRequest,

) -> Response[JobAccepted | ProblemBody]:
    """ 
    Args:
        body (Level3Request | OperabilityJobRequest | ScenarioRequest | StudyRequest |
            SweepRequest): A job request, by its `kind`.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[JobAccepted | ProblemBody]
     """


    kwargs = _get_kwargs(
        body=body,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    *,
    client: AuthenticatedClient,
    body: Level3Request | OperabilityJobRequest | ScenarioRequest | StudyRequest | SweepRequest,

) -> JobAccepted | ProblemBody | None:
    """ 
    Args:
        body (Level3Request | OperabilityJobRequest | ScenarioRequest | StudyRequest |
            SweepRequest): A job request, by its `kind`.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        JobAccepted | ProblemBody
     """


    return (await asyncio_detailed(
        client=client,
body=body,

    )).parsed
