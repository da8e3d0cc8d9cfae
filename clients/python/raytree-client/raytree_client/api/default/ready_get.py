from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.error import Error
from ...models.ready_get_response_200 import ReadyGetResponse200
from typing import cast



def _get_kwargs(
    
) -> dict[str, Any]:
    

    

    

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/readyz",
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Error | ReadyGetResponse200 | None:
    if response.status_code == 200:
        response_200 = ReadyGetResponse200.from_dict(response.json())



        return response_200

    if response.status_code == 503:
        response_503 = Error.from_dict(response.json())



        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Error | ReadyGetResponse200]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,

) -> Response[Error | ReadyGetResponse200]:
    """ Readiness

     200 while the server takes new jobs; 503 while it drains on shutdown (code shutting_down), reads
    back its stored jobs at start with --data-dir (code recovering), or, with --redis, cannot reach its
    Redis (code unavailable). Liveness, /healthz, stays 200.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Error | ReadyGetResponse200]
     """


    kwargs = _get_kwargs(
        
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    *,
    client: AuthenticatedClient | Client,

) -> Error | ReadyGetResponse200 | None:
    """ Readiness

     200 while the server takes new jobs; 503 while it drains on shutdown (code shutting_down), reads
    back its stored jobs at start with --data-dir (code recovering), or, with --redis, cannot reach its
    Redis (code unavailable). Liveness, /healthz, stays 200.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Error | ReadyGetResponse200
     """


    return sync_detailed(
        client=client,

    ).parsed

async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,

) -> Response[Error | ReadyGetResponse200]:
    """ Readiness

     200 while the server takes new jobs; 503 while it drains on shutdown (code shutting_down), reads
    back its stored jobs at start with --data-dir (code recovering), or, with --redis, cannot reach its
    Redis (code unavailable). Liveness, /healthz, stays 200.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Error | ReadyGetResponse200]
     """


    kwargs = _get_kwargs(
        
    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    *,
    client: AuthenticatedClient | Client,

) -> Error | ReadyGetResponse200 | None:
    """ Readiness

     200 while the server takes new jobs; 503 while it drains on shutdown (code shutting_down), reads
    back its stored jobs at start with --data-dir (code recovering), or, with --redis, cannot reach its
    Redis (code unavailable). Liveness, /healthz, stays 200.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Error | ReadyGetResponse200
     """


    return (await asyncio_detailed(
        client=client,

    )).parsed
