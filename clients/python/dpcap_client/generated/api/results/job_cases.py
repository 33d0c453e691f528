from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.cases_format import CasesFormat
from ...models.level_3_search_case import Level3SearchCase
from ...models.operability_chunk_case import OperabilityChunkCase
from ...models.problem_body import ProblemBody
from ...models.scenario_case import ScenarioCase
from ...models.study_variant_case import StudyVariantCase
from ...models.sweep_case import SweepCase
from ...types import File, FileTypes
from ...types import UNSET, Unset
from io import BytesIO
from typing import cast



def _get_kwargs(
    id: int,
    *,
    format_: CasesFormat | Unset = UNSET,
    limit: int | Unset = UNSET,
    cursor: str | Unset = UNSET,

) -> dict[str, Any]:
    

    

    params: dict[str, Any] = {}

    json_format_: str | Unset = UNSET
    if not isinstance(format_, Unset):
        json_format_ = format_.value

    params["format"] = json_format_

    params["limit"] = limit

    params["cursor"] = cursor


    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}


    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/jobs/{id}/cases".format(id=quote(str(id), safe=""),),
        "params": params,
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> File | ProblemBody | list[Level3SearchCase | OperabilityChunkCase | ScenarioCase | StudyVariantCase | SweepCase] | None:
    if response.status_code == 200:
        response_200 = []
        _response_200 = response.json()
        for response_200_item_data in (_response_200):
            def _parse_response_200_item(data: object) -> Level3SearchCase | OperabilityChunkCase | ScenarioCase | StudyVariantCase | SweepCase:
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_case_doc_type_0 = SweepCase.from_dict(data)



                    return componentsschemas_case_doc_type_0
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_case_doc_type_1 = ScenarioCase.from_dict(data)



                    return componentsschemas_case_doc_type_1
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_case_doc_type_2 = Level3SearchCase.from_dict(data)



                    return componentsschemas_case_doc_type_2
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_case_doc_type_3 = OperabilityChunkCase.from_dict(data)



                    return componentsschemas_case_doc_type_3
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_case_doc_type_4 = StudyVariantCase.from_dict(data)



                return componentsschemas_case_doc_type_4

            response_200_item = _parse_response_200_item(response_200_item_data)

            response_200.append(response_200_item)

        return response_200

    if response.status_code == 206:
        response_206 = File(
             payload = BytesIO(response.content)
        )



        return response_206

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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[File | ProblemBody | list[Level3SearchCase | OperabilityChunkCase | ScenarioCase | StudyVariantCase | SweepCase]]:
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
    format_: CasesFormat | Unset = UNSET,
    limit: int | Unset = UNSET,
    cursor: str | Unset = UNSET,

) -> Response[File | ProblemBody | list[Level3SearchCase | OperabilityChunkCase | ScenarioCase | StudyVariantCase | SweepCase]]:
    """ 
    Args:
        id (int):
        format_ (CasesFormat | Unset): `json` (the default: one array), `ndjson` (one document per
            line, streamed) or `parquet` (one
            row per document, one column per field).
        limit (int | Unset):
        cursor (str | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[File | ProblemBody | list[Level3SearchCase | OperabilityChunkCase | ScenarioCase | StudyVariantCase | SweepCase]]
     """


    kwargs = _get_kwargs(
        id=id,
format_=format_,
limit=limit,
cursor=cursor,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    id: int,
    *,
    client: AuthenticatedClient | Client,
    format_: CasesFormat | Unset = UNSET,
    limit: int | Unset = UNSET,
    cursor: str | Unset = UNSET,

) -> File | ProblemBody | list[Level3SearchCase | OperabilityChunkCase | ScenarioCase | StudyVariantCase | SweepCase] | None:
    """ 
    Args:
        id (int):
        format_ (CasesFormat | Unset): `json` (the default: one array), `ndjson` (one document per
            line, streamed) or `parquet` (one
            row per document, one column per field).
        limit (int | Unset):
        cursor (str | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        File | ProblemBody | list[Level3SearchCase | OperabilityChunkCase | ScenarioCase | StudyVariantCase | SweepCase]
     """


    return sync_detailed(
        id=id,
client=client,
format_=format_,
limit=limit,
cursor=cursor,

    ).parsed

async def asyncio_detailed(
    id: int,
    *,
    client: AuthenticatedClient | Client,
    format_: CasesFormat | Unset = UNSET,
    limit: int | Unset = UNSET,
    cursor: str | Unset = UNSET,

) -> Response[File | ProblemBody | list[Level3SearchCase | OperabilityChunkCase | ScenarioCase | StudyVariantCase | SweepCase]]:
    """ 
    Args:
        id (int):
        format_ (CasesFormat | Unset): `json` (the default: one array), `ndjson` (one document per
            line, streamed) or `parquet` (one
            row per document, one column per field).
        limit (int | Unset):
        cursor (str | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[File | ProblemBody | list[Level3SearchCase | OperabilityChunkCase | ScenarioCase | StudyVariantCase | SweepCase]]
     """


    kwargs = _get_kwargs(
        id=id,
format_=format_,
limit=limit,
cursor=cursor,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    id: int,
    *,
    client: AuthenticatedClient | Client,
    format_: CasesFormat | Unset = UNSET,
    limit: int | Unset = UNSET,
    cursor: str | Unset = UNSET,

) -> File | ProblemBody | list[Level3SearchCase | OperabilityChunkCase | ScenarioCase | StudyVariantCase | SweepCase] | None:
    """ 
    Args:
        id (int):
        format_ (CasesFormat | Unset): `json` (the default: one array), `ndjson` (one document per
            line, streamed) or `parquet` (one
            row per document, one column per field).
        limit (int | Unset):
        cursor (str | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        File | ProblemBody | list[Level3SearchCase | OperabilityChunkCase | ScenarioCase | StudyVariantCase | SweepCase]
     """


    return (await asyncio_detailed(
        id=id,
client=client,
format_=format_,
limit=limit,
cursor=cursor,

    )).parsed
