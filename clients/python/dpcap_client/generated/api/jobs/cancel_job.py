from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.job_doc import JobDoc
from ...models.problem_body import ProblemBody
from ...models.purged import Purged
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    id: int,
    *,
    purge: bool | Unset = UNSET,

) -> dict[str, Any]:
    

    

    params: dict[str, Any] = {}

    params["purge"] = purge


    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}


    _kwargs: dict[str, Any] = {
        "method": "delete",
        "url": "/api/v1/jobs/{id}".format(id=quote(str(id), safe=""),),
        "params": params,
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> JobDoc | Purged | ProblemBody | None:
    if response.status_code == 200:
        def _parse_response_200(data: object) -> JobDoc | Purged:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_deleted_type_0 = JobDoc.from_dict(data)



                return componentsschemas_deleted_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_deleted_type_1 = Purged.from_dict(data)



            return componentsschemas_deleted_type_1

        response_200 = _parse_response_200(response.json())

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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[JobDoc | Purged | ProblemBody]:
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
    purge: bool | Unset = UNSET,

) -> Response[JobDoc | Purged | ProblemBody]:
    """ 
    Args:
        id (int):
        purge (bool | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[JobDoc | Purged | ProblemBody]
     """


    kwargs = _get_kwargs(
        id=id,
purge=purge,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    id: int,
    *,
    client: AuthenticatedClient,
    purge: bool | Unset = UNSET,

) -> JobDoc | Purged | ProblemBody | None:
    """ 
    Args:
        id (int):
        purge (bool | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        JobDoc | Purged | ProblemBody
     """


    return sync_detailed(
        id=id,
client=client,
purge=purge,

    ).parsed

async def asyncio_detailed(
    id: int,
    *,
    client: AuthenticatedClient,
    purge: bool | Unset = UNSET,

) -> Response[JobDoc | Purged | ProblemBody]:
    """ 
    Args:
        id (int):
        purge (bool | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[JobDoc | Purged | ProblemBody]
     """


    kwargs = _get_kwargs(
        id=id,
purge=purge,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    id: int,
    *,
    client: AuthenticatedClient,
    purge: bool | Unset = UNSET,

) -> JobDoc | Purged | ProblemBody | None:
    """ 
    Args:
        id (int):
        purge (bool | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        JobDoc | Purged | ProblemBody
     """


    return (await asyncio_detailed(
        id=id,
client=client,
purge=purge,

    )).parsed
