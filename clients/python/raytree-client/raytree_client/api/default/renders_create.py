from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.error import Error
from ...models.job import Job
from ...models.raytree_scene_v1 import RaytreeSceneV1
from ...types import File, FileTypes
from ...types import UNSET, Unset
from io import BytesIO
from typing import cast



def _get_kwargs(
    *,
    body: RaytreeSceneV1,
    wait: bool | Unset = False,
    cache: bool | Unset = True,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}


    

    params: dict[str, Any] = {}

    params["wait"] = wait

    params["cache"] = cache


    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}


    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/renders",
        "params": params,
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Error | File | Job | None:
    if response.status_code == 200:
        response_200 = File(
             payload = BytesIO(response.content)
        )



        return response_200

    if response.status_code == 202:
        response_202 = Job.from_dict(response.json())



        return response_202

    if response.status_code == 400:
        response_400 = Error.from_dict(response.json())



        return response_400

    if response.status_code == 401:
        response_401 = Error.from_dict(response.json())



        return response_401

    if response.status_code == 408:
        response_408 = Error.from_dict(response.json())



        return response_408

    if response.status_code == 409:
        response_409 = Error.from_dict(response.json())



        return response_409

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

    if response.status_code == 500:
        response_500 = Error.from_dict(response.json())



        return response_500

    if response.status_code == 503:
        response_503 = Error.from_dict(response.json())



        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Error | File | Job]:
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
    wait: bool | Unset = False,
    cache: bool | Unset = True,

) -> Response[Error | File | Job]:
    """ Queue a render of a scene

     The body is a scene v1 (JSON), or an NFF scene (the Standard Procedural Databases' format) sent as
    `application/x-nff` or `text/plain`, read into scene v1 (see docs/scenes.md, "NFF"): an NFF file
    that does not read is 400 `malformed_nff` with its line and column; an object that breaks a rule is
    422 at its JSON path, its NFF line in the message. A `multipart/form-data` body carries the scene
    (JSON or NFF) in a part named `scene` and mesh files (`.ply`, `.obj`) in other parts, each by the
    file name a mesh's `"file"` names; without such a part a `"file"` is read from the server's
    `--assets` folder (never outside it) or refused with 422 at `objects[i].file`.

    Args:
        wait (bool | Unset):  Default: False.
        cache (bool | Unset):  Default: True.
        body (RaytreeSceneV1): A scene, generic over the form of its tagged lists so that parsing
            can first read them as
            raw JSON (keeping the JSON path of every error inside them) and then type each entry.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Error | File | Job]
     """


    kwargs = _get_kwargs(
        body=body,
wait=wait,
cache=cache,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    *,
    client: AuthenticatedClient | Client,
    body: RaytreeSceneV1,
    wait: bool | Unset = False,
    cache: bool | Unset = True,

) -> Error | File | Job | None:
    """ Queue a render of a scene

     The body is a scene v1 (JSON), or an NFF scene (the Standard Procedural Databases' format) sent as
    `application/x-nff` or `text/plain`, read into scene v1 (see docs/scenes.md, "NFF"): an NFF file
    that does not read is 400 `malformed_nff` with its line and column; an object that breaks a rule is
    422 at its JSON path, its NFF line in the message. A `multipart/form-data` body carries the scene
    (JSON or NFF) in a part named `scene` and mesh files (`.ply`, `.obj`) in other parts, each by the
    file name a mesh's `"file"` names; without such a part a `"file"` is read from the server's
    `--assets` folder (never outside it) or refused with 422 at `objects[i].file`.

    Args:
        wait (bool | Unset):  Default: False.
        cache (bool | Unset):  Default: True.
        body (RaytreeSceneV1): A scene, generic over the form of its tagged lists so that parsing
            can first read them as
            raw JSON (keeping the JSON path of every error inside them) and then type each entry.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Error | File | Job
     """


    return sync_detailed(
        client=client,
body=body,
wait=wait,
cache=cache,

    ).parsed

async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: RaytreeSceneV1,
    wait: bool | Unset = False,
    cache: bool | Unset = True,

) -> Response[Error | File | Job]:
    """ Queue a render of a scene

     The body is a scene v1 (JSON), or an NFF scene (the Standard Procedural Databases' format) sent as
    `application/x-nff` or `text/plain`, read into scene v1 (see docs/scenes.md, "NFF"): an NFF file
    that does not read is 400 `malformed_nff` with its line and column; an object that breaks a rule is
    422 at its JSON path, its NFF line in the message. A `multipart/form-data` body carries the scene
    (JSON or NFF) in a part named `scene` and mesh files (`.ply`, `.obj`) in other parts, each by the
    file name a mesh's `"file"` names; without such a part a `"file"` is read from the server's
    `--assets` folder (never outside it) or refused with 422 at `objects[i].file`.

    Args:
        wait (bool | Unset):  Default: False.
        cache (bool | Unset):  Default: True.
        body (RaytreeSceneV1): A scene, generic over the form of its tagged lists so that parsing
            can first read them as
            raw JSON (keeping the JSON path of every error inside them) and then type each entry.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Error | File | Job]
     """


    kwargs = _get_kwargs(
        body=body,
wait=wait,
cache=cache,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    body: RaytreeSceneV1,
    wait: bool | Unset = False,
    cache: bool | Unset = True,

) -> Error | File | Job | None:
    """ Queue a render of a scene

     The body is a scene v1 (JSON), or an NFF scene (the Standard Procedural Databases' format) sent as
    `application/x-nff` or `text/plain`, read into scene v1 (see docs/scenes.md, "NFF"): an NFF file
    that does not read is 400 `malformed_nff` with its line and column; an object that breaks a rule is
    422 at its JSON path, its NFF line in the message. A `multipart/form-data` body carries the scene
    (JSON or NFF) in a part named `scene` and mesh files (`.ply`, `.obj`) in other parts, each by the
    file name a mesh's `"file"` names; without such a part a `"file"` is read from the server's
    `--assets` folder (never outside it) or refused with 422 at `objects[i].file`.

    Args:
        wait (bool | Unset):  Default: False.
        cache (bool | Unset):  Default: True.
        body (RaytreeSceneV1): A scene, generic over the form of its tagged lists so that parsing
            can first read them as
            raw JSON (keeping the JSON path of every error inside them) and then type each entry.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Error | File | Job
     """


    return (await asyncio_detailed(
        client=client,
body=body,
wait=wait,
cache=cache,

    )).parsed
