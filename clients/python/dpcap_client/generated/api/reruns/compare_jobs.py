from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.comparison import Comparison
from ...models.problem_body import ProblemBody
from ...models.table_format import TableFormat
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    a: int,
    b: int,
    *,
    format_: TableFormat | Unset = UNSET,

) -> dict[str, Any]:
    

    

    params: dict[str, Any] = {}

    json_format_: str | Unset = UNSET
    if not isinstance(format_, Unset):
        json_format_ = format_.value

    params["format"] = json_format_


    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}


    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/jobs/{a}/compare/{b}".format(a=quote(str(a), safe=""),b=quote(str(b), safe=""),),
        "params": params,
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Comparison | ProblemBody | None:
    if response.status_code == 200:
        response_200 = Comparison.from_dict(response.json())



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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Comparison | ProblemBody]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    a: int,
    b: int,
    *,
    client: AuthenticatedClient | Client,
    format_: TableFormat | Unset = UNSET,

) -> Response[Comparison | ProblemBody]:
    """ The polar difference of two sweeps over the same directions: b minus a, per direction.

    Args:
        a (int):
        b (int):
        format_ (TableFormat | Unset): The `format` of the endpoints that answer JSON (the
            default) or CSV, and no Parquet: the
            schema their parameter documents (they parse `Format` and refuse `parquet` with a 422).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Comparison | ProblemBody]
     """


    kwargs = _get_kwargs(
        a=a,
b=b,
format_=format_,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    a: int,
    b: int,
    *,
    client: AuthenticatedClient | Client,
    format_: TableFormat | Unset = UNSET,

) -> Comparison | ProblemBody | None:
    """ The polar difference of two sweeps over the same directions: b minus a, per direction.

    Args:
        a (int):
        b (int):
        format_ (TableFormat | Unset): The `format` of the endpoints that answer JSON (the
            default) or CSV, and no Parquet: the
            schema their parameter documents (they parse `Format` and refuse `parquet` with a 422).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Comparison | ProblemBody
     """


    return sync_detailed(
        a=a,
b=b,
client=client,
format_=format_,

    ).parsed

async def asyncio_detailed(
    a: int,
    b: int,
    *,
    client: AuthenticatedClient | Client,
    format_: TableFormat | Unset = UNSET,

) -> Response[Comparison | ProblemBody]:
    """ The polar difference of two sweeps over the same directions: b minus a, per direction.

    Args:
        a (int):
        b (int):
        format_ (TableFormat | Unset): The `format` of the endpoints that answer JSON (the
            default) or CSV, and no Parquet: the
            schema their parameter documents (they parse `Format` and refuse `parquet` with a 422).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Comparison | ProblemBody]
     """


    kwargs = _get_kwargs(
        a=a,
b=b,
format_=format_,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    a: int,
    b: int,
    *,
    client: AuthenticatedClient | Client,
    format_: TableFormat | Unset = UNSET,

) -> Comparison | ProblemBody | None:
    """ The polar difference of two sweeps over the same directions: b minus a, per direction.

    Args:
        a (int):
        b (int):
        format_ (TableFormat | Unset): The `format` of the endpoints that answer JSON (the
            default) or CSV, and no Parquet: the
            schema their parameter documents (they parse `Format` and refuse `parquet` with a 422).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Comparison | ProblemBody
     """


    return (await asyncio_detailed(
        a=a,
b=b,
client=client,
format_=format_,

    )).parsed
