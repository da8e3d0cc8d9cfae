from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.error import Error
from ...models.raytree_scene_v1 import RaytreeSceneV1
from ...models.validate_create_response_200 import ValidateCreateResponse200
from typing import cast



def _get_kwargs(
    *,
    body: RaytreeSceneV1,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}


    

    

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/validate",
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Error | ValidateCreateResponse200 | None:
    if response.status_code == 200:
        response_200 = ValidateCreateResponse200.from_dict(response.json())



        return response_200

    if response.status_code == 400:
        response_400 = Error.from_dict(response.json())



        return response_400

    if response.status_code == 401:
        response_401 = Error.from_dict(response.json())



        return response_401

    if response.status_code == 408:
        response_408 = Error.from_dict(response.json())



        return response_408

    if response.status_code == 413:
        response_413 = Error.from_dict(response.json())



        return response_413

    if response.status_code == 415:
        response_415 = Error.from_dict(response.json())



        return response_415

    if response.status_code == 422:
        response_422 = Error.from_dict(response.json())



        return response_422

    if response.status_code == 429:
        response_429 = Error.from_dict(response.json())



        return response_429

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Error | ValidateCreateResponse200]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: RaytreeSceneV1,

) -> Response[Error | ValidateCreateResponse200]:
    """ Validate a scene without rendering it

     The checks a submit makes (NFF bodies too, as for a submit), and nothing queued: 200 with the
    image's size, the ray bound and the warnings (what the scene's readers skipped or did not use), or
    the error a submit would get, at its JSON path. The explorer's editor calls it as you type.

    Args:
        body (RaytreeSceneV1): A scene, generic over the form of its tagged lists so that parsing
            can first read them as
            raw JSON (keeping the JSON path of every error inside them) and then type each entry.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Error | ValidateCreateResponse200]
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
    client: AuthenticatedClient | Client,
    body: RaytreeSceneV1,

) -> Error | ValidateCreateResponse200 | None:
    """ Validate a scene without rendering it

     The checks a submit makes (NFF bodies too, as for a submit), and nothing queued: 200 with the
    image's size, the ray bound and the warnings (what the scene's readers skipped or did not use), or
    the error a submit would get, at its JSON path. The explorer's editor calls it as you type.

    Args:
        body (RaytreeSceneV1): A scene, generic over the form of its tagged lists so that parsing
            can first read them as
            raw JSON (keeping the JSON path of every error inside them) and then type each entry.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Error | ValidateCreateResponse200
     """


    return sync_detailed(
        client=client,
body=body,

    ).parsed

async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: RaytreeSceneV1,

) -> Response[Error | ValidateCreateResponse200]:
    """ Validate a scene without rendering it

     The checks a submit makes (NFF bodies too, as for a submit), and nothing queued: 200 with the
    image's size, the ray bound and the warnings (what the scene's readers skipped or did not use), or
    the error a submit would get, at its JSON path. The explorer's editor calls it as you type.

    Args:
        body (RaytreeSceneV1): A scene, generic over the form of its tagged lists so that parsing
            can first read them as
            raw JSON (keeping the JSON path of every error inside them) and then type each entry.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Error | ValidateCreateResponse200]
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
    client: AuthenticatedClient | Client,
    body: RaytreeSceneV1,

) -> Error | ValidateCreateResponse200 | None:
    """ Validate a scene without rendering it

     The checks a submit makes (NFF bodies too, as for a submit), and nothing queued: 200 with the
    image's size, the ray bound and the warnings (what the scene's readers skipped or did not use), or
    the error a submit would get, at its JSON path. The explorer's editor calls it as you type.

    Args:
        body (RaytreeSceneV1): A scene, generic over the form of its tagged lists so that parsing
            can first read them as
            raw JSON (keeping the JSON path of every error inside them) and then type each entry.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Error | ValidateCreateResponse200
     """


    return (await asyncio_detailed(
        client=client,
body=body,

    )).parsed
