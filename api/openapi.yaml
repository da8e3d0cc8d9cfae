openapi: 3.1.0
info:
  title: raytree
  version: 0.1.0
  description: |
    A recursive (Whitted-style) ray tracer as a render service. POST a scene (scene v1, see
    `scene.schema.json`) to render it to a PNG, or ask for the ray tree of any pixel
    (`raytree.schema.json`): every primary, reflected, refracted and shadow ray with what it
    hit and what it contributed.

    Every error has the `Error` shape. A method a path does not take answers 405
    (`method_not_allowed`) with an `Allow` header. Errors raised before a request reaches
    a route have the same shape: 400 (`bad_request`, a garbage request line), 414
    (`uri_too_long`), 431 (`header_too_large`), 408 (`body_timeout`, a body slower than
    --body-min-rate), and 503 (`too_many_connections`, past --max-connections; the
    connection is then closed).

    With `--api-keys` every `/v1/` request needs `Authorization: Bearer KEY` (401
    otherwise) and sees only its key's jobs; without it no key is asked for. `/healthz`,
    `/readyz`, `/metrics`, `/openapi.json`, the explorer page (`/`, `/explorer/...`) and the
    example scenes (`/v1/examples`) never need one.

    The scene schema (`components.schemas.Scene`) is `scene.schema.json` with the bounds
    of the serving instance's limits (`--max-dimension`, `--max-samples`, ...): the copy
    served at `/openapi.json` carries them. Rules a schema cannot state — a material name
    that must be defined, a mesh index below the vertex count, a shape that must not be
    degenerate, width × height, the ray budget — are checked by the server and answered
    with 422 naming the JSON path.
servers:
  - url: http://127.0.0.1:8080
security:
  - bearer: []
paths:
  /v1/renders:
    post:
      summary: Queue a render of a scene
      description: >-
        The body is a scene v1 (JSON), or an NFF scene (the Standard Procedural Databases'
        format) sent as `application/x-nff` or `text/plain`, read into scene v1 (see
        docs/scenes.md, "NFF"): an NFF file that does not read is 400 `malformed_nff` with its
        line and column; an object that breaks a rule is 422 at its JSON path, its NFF line in
        the message. A `multipart/form-data` body carries the scene (JSON or NFF) in a part
        named `scene` and mesh files (`.ply`, `.obj`) in other parts, each by the file name a
        mesh's `"file"` names; without such a part a `"file"` is read from the server's
        `--assets` folder (never outside it) or refused with 422 at `objects[i].file`.
      operationId: renders_create
      parameters:
        - name: wait
          in: query
          description: Wait for the render (bounded by RAYTREE_WAIT_SECS) and answer with the PNG.
          schema: {type: boolean, default: false}
        - name: cache
          in: query
          description: "Answer from the result cache when a done job holds the same scene (the same canonical JSON, the same renderer version): the new job is created done, with `cached: true`, sharing that job's image and scene. false renders anew (its result then serves later submits)."
          schema: {type: boolean, default: true}
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: "#/components/schemas/Scene"}
      responses:
        "200":
          description: "With wait=true: the rendered image."
          content:
            image/png: {schema: {type: string, format: binary}}
        "202":
          description: The job was queued (or wait=true timed out); poll the Location.
          headers:
            Location: {schema: {type: string}, description: The job's URL.}
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Job"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "408": {$ref: "#/components/responses/BodyTimeout"}
        "409": {$ref: "#/components/responses/Conflict"}
        "413": {$ref: "#/components/responses/TooLarge"}
        "415": {$ref: "#/components/responses/Unsupported"}
        "422": {$ref: "#/components/responses/Invalid"}
        "429":
          description: >-
            The queue is full (queue_full: its job count, or the memory its scenes may take),
            this key has --key-max-jobs jobs queued or running (too_many_jobs), or it is over
            its request rate (rate_limited); retry after the given seconds.
          headers:
            Retry-After: {schema: {type: integer, minimum: 1}}
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Error"}
        "500": {$ref: "#/components/responses/Failed"}
        "503": {$ref: "#/components/responses/ShuttingDown"}
  /v1/renders/{id}:
    parameters:
      - {$ref: "#/components/parameters/JobId"}
    get:
      summary: The status of a job
      operationId: renders_get
      responses:
        "200":
          description: The job.
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Job"}
        "404": {$ref: "#/components/responses/NotFound"}
        "410": {$ref: "#/components/responses/Gone"}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "429": {$ref: "#/components/responses/RateLimited"}
        "503": {$ref: "#/components/responses/ShuttingDown"}
    delete:
      summary: Delete a job, cancelling it if it is queued or running
      description: >-
        From then on the job is unknown (404) to every request. A queued job is cancelled; a
        running one stops within about 100 ms, and event streams already following it end
        with its cancelled status.
      operationId: renders_delete
      responses:
        "200":
          description: A queued or running job was cancelled; the job as it ended.
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Job"}
        "204": {description: "A finished job was forgotten."}
        "404": {$ref: "#/components/responses/NotFound"}
        "410": {$ref: "#/components/responses/Gone"}
        "500": {$ref: "#/components/responses/Failed"}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "429": {$ref: "#/components/responses/RateLimited"}
        "503": {$ref: "#/components/responses/ShuttingDown"}
  /v1/renders/{id}/image:
    parameters:
      - {$ref: "#/components/parameters/JobId"}
    get:
      summary: The rendered PNG
      operationId: renders_image
      responses:
        "200":
          description: sRGB-encoded 8-bit RGB PNG, top row first.
          content:
            image/png: {schema: {type: string, format: binary}}
        "404": {$ref: "#/components/responses/NotFound"}
        "409": {$ref: "#/components/responses/Conflict"}
        "410": {$ref: "#/components/responses/Gone"}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "429": {$ref: "#/components/responses/RateLimited"}
        "503": {$ref: "#/components/responses/ShuttingDown"}
  /v1/renders/{id}/trace:
    parameters:
      - {$ref: "#/components/parameters/JobId"}
      - {name: x, in: query, required: true, description: "Column, 0 at the left; below the image's width (422 otherwise).", schema: {type: integer, minimum: 0}}
      - {name: y, in: query, required: true, description: "Row, 0 at the top; below the image's height (422 otherwise).", schema: {type: integer, minimum: 0}}
    get:
      summary: The ray tree of one pixel of the job's scene (computed on demand, any time)
      operationId: renders_trace
      responses:
        "200":
          description: The ray tree.
          content:
            application/json:
              schema: {$ref: "#/components/schemas/RayTree"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "404": {$ref: "#/components/responses/NotFound"}
        "409": {$ref: "#/components/responses/Conflict"}
        "410": {$ref: "#/components/responses/Gone"}
        "422": {$ref: "#/components/responses/Invalid"}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "429": {$ref: "#/components/responses/RateLimited"}
        "503": {$ref: "#/components/responses/ShuttingDown"}
  /v1/renders/{id}/events:
    parameters:
      - {$ref: "#/components/parameters/JobId"}
    get:
      summary: Server-sent events of a job
      description: |
        `progress` events (`{"id", "status", "progress", "queue_position", "stats"}`, the stats
        counted so far) while the job waits
        and renders, then one `status` event carrying the final Job; then the stream ends.
      operationId: renders_events
      responses:
        "200":
          description: An event stream.
          content:
            text/event-stream:
              schema:
                description: One server-sent event.
                type: object
                required: [event, data]
                properties:
                  event: {type: string, enum: [progress, status, error]}
                  data:
                    type: string
                    description: "JSON: for progress {id, status, progress, queue_position, stats}; for status the Job; for error (the job store out of reach for 10 s, or the job forgotten: the stream's last event) the Error."
                    contentMediaType: application/json
                  id: {type: string}
                  retry: {type: integer}
        "404": {$ref: "#/components/responses/NotFound"}
        "410": {$ref: "#/components/responses/Gone"}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "429": {$ref: "#/components/responses/RateLimited"}
        "503": {$ref: "#/components/responses/ShuttingDown"}
  /v1/trace:
    post:
      summary: The ray tree of one pixel of a scene
      operationId: trace_create
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              additionalProperties: false
              required: [scene, pixel]
              properties:
                scene: {$ref: "#/components/schemas/Scene"}
                pixel:
                  type: array
                  items: {type: integer, minimum: 0}
                  minItems: 2
                  maxItems: 2
      responses:
        "200":
          description: The ray tree.
          content:
            application/json:
              schema: {$ref: "#/components/schemas/RayTree"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "408": {$ref: "#/components/responses/BodyTimeout"}
        "413": {$ref: "#/components/responses/TooLarge"}
        "415": {$ref: "#/components/responses/Unsupported"}
        "422": {$ref: "#/components/responses/Invalid"}
        "429": {$ref: "#/components/responses/RateLimited"}
  /v1/renders/{id}/classes:
    parameters:
      - {$ref: "#/components/parameters/JobId"}
    get:
      summary: Adaptive sampling's class of each pixel
      description: >-
        A grey PNG the size of the image: 85 where the pixel was smooth (the mean of its
        corners), 170 checked (four more samples agreed), 255 refined (supersampled). Only for
        a done adaptive job rendered by this process: 409 `no_pixel_classes` otherwise
        (uniform sampling, a job read back after a restart, or one rendered by Redis
        workers), 409 `not_finished` before it is done.
      operationId: renders_classes
      responses:
        "200":
          description: 8-bit grey PNG, top row first.
          content:
            image/png: {schema: {type: string, format: binary}}
        "404": {$ref: "#/components/responses/NotFound"}
        "409": {$ref: "#/components/responses/Conflict"}
        "410": {$ref: "#/components/responses/Gone"}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "429": {$ref: "#/components/responses/RateLimited"}
        "503": {$ref: "#/components/responses/ShuttingDown"}
  /v1/validate:
    post:
      summary: Validate a scene without rendering it
      description: >-
        The checks a submit makes (NFF bodies too, as for a submit), and nothing queued: 200 with the image's size, the ray
        bound and the warnings (what the scene's readers skipped or did not use), or the error
        a submit would get, at its JSON path. The explorer's editor calls it as you type.
      operationId: validate_create
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: "#/components/schemas/Scene"}
      responses:
        "200":
          description: The scene is valid.
          content:
            application/json:
              schema:
                type: object
                required: [valid, width, height, estimated_max_rays, warnings]
                properties:
                  valid: {type: boolean, const: true}
                  width: {type: integer, minimum: 1}
                  height: {type: integer, minimum: 1}
                  estimated_max_rays: {type: number, minimum: 0}
                  warnings:
                    type: array
                    items: {$ref: "#/components/schemas/Warning"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "408": {$ref: "#/components/responses/BodyTimeout"}
        "413": {$ref: "#/components/responses/TooLarge"}
        "415": {$ref: "#/components/responses/Unsupported"}
        "422": {$ref: "#/components/responses/Invalid"}
        "429": {$ref: "#/components/responses/RateLimited"}
  /v1/examples:
    get:
      summary: The example scenes
      operationId: examples_get
      security: []
      responses:
        "200":
          description: The scenes of the repository's `scenes/`, compiled into the server.
          content:
            application/json:
              schema:
                type: object
                required: [examples]
                properties:
                  examples:
                    type: array
                    items:
                      type: object
                      required: [name, title, href]
                      properties:
                        name: {type: string}
                        title: {type: string}
                        href: {type: string}
  /v1/examples/{name}:
    parameters:
      - {name: name, in: path, required: true, schema: {type: string}}
    get:
      summary: One example scene
      operationId: example_get
      security: []
      responses:
        "200":
          description: >-
            The scene, as in `scenes/NAME.json`: scene v1 (`scene.schema.json`), which may ask
            for more than this server's limits allow (then a submit of it is a 422).
          content:
            application/json:
              schema: {type: object, required: [camera, objects]}
        "404": {$ref: "#/components/responses/NotFound"}
  /:
    get:
      summary: The ray-tree explorer
      description: >-
        A page to edit and render scenes and explore any pixel's ray tree (in 2D over the
        image and in 3D). Its script and style are served under `/explorer/`; nothing it
        loads comes from elsewhere.
      operationId: index_get
      security: []
      responses:
        "200":
          description: The page.
          content:
            text/html: {schema: {type: string}}
  /docs:
    get:
      summary: The API reference
      description: This description laid out as a page (from `/openapi.json`, by a script served with it).
      operationId: docs_get
      security: []
      responses:
        "200":
          description: The page.
          content:
            text/html: {schema: {type: string}}
  /explorer/{file}:
    parameters:
      - {name: file, in: path, required: true, schema: {type: string}}
    get:
      summary: A file of the explorer page
      operationId: asset_get
      security: []
      responses:
        "200":
          description: A script or a style sheet.
          content:
            text/javascript: {schema: {type: string}}
            text/css: {schema: {type: string}}
        "404": {$ref: "#/components/responses/NotFound"}
  /favicon.ico:
    get:
      summary: The explorer's icon
      operationId: favicon_get
      security: []
      responses:
        "200":
          description: The icon, an SVG image.
          content:
            image/svg+xml: {schema: {type: string}}
  /healthz:
    get:
      summary: Liveness
      operationId: health_get
      security: []
      responses:
        "200":
          description: The server is up.
          content:
            application/json:
              schema:
                type: object
                required: [status]
                properties:
                  status: {type: string, const: ok}
                  version: {type: string}
  /readyz:
    get:
      summary: Readiness
      description: 200 while the server takes new jobs; 503 while it drains on shutdown (code shutting_down), reads back its stored jobs at start with --data-dir (code recovering), or, with --redis, cannot reach its Redis (code unavailable). Liveness, /healthz, stays 200.
      operationId: ready_get
      security: []
      responses:
        "200":
          description: Ready for work.
          content:
            application/json:
              schema:
                type: object
                required: [status]
                properties:
                  status: {type: string, const: ready}
        "503": {$ref: "#/components/responses/ShuttingDown"}
  /metrics:
    get:
      summary: Prometheus metrics
      description: Queue depth, jobs by state, render seconds, rays by kind, rays per second, branch terminations.
      operationId: metrics_get
      security: []
      responses:
        "200":
          description: Prometheus text exposition format.
          content:
            text/plain: {schema: {type: string}}
        "503": {$ref: "#/components/responses/ShuttingDown"}
  /openapi.json:
    get:
      summary: This document, as JSON
      operationId: openapi_get
      security: []
      responses:
        "200":
          description: The OpenAPI document.
          content:
            application/json: {schema: {type: object}}
components:
  parameters:
    JobId:
      name: id
      in: path
      required: true
      schema: {type: string, format: uuid}
  securitySchemes:
    bearer:
      type: http
      scheme: bearer
      description: An API key from `raytree api-key NAME`, on servers started with --api-keys.
  responses:
    BadRequest:
      description: Malformed JSON or query parameters.
      content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
    Invalid:
      description: >-
        A scene or request that breaks a rule or a limit; `path` names the JSON path. Scene
        JSON is read strictly: a key repeated in one object, an array where an object belongs
        and a number beyond the f64 range are errors at their path. A scene larger on its own
        than the server keeps for finished jobs is `limit_exceeded` with no path. A render (with
        wait=true) or a ray tree that casts more rays than render.max_rays or the server's
        --max-rays-per-job is `budget_exceeded`; a render past --max-render-secs
        `wall_time_exceeded`.
      content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
    TooLarge:
      description: The request body is over the size limit.
      content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
    Unsupported:
      description: The body is not JSON (no Content-Type, or another one), or its Content-Encoding is not gzip.
      content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
    NotFound:
      description: No such job (never created, or deleted).
      content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
    Gone:
      description: The job's result expired (TTL or memory bound) and was discarded (expired); or, with --redis, the job was accepted but the Redis that held it has lost it, restarted without persistence or flushed since (lost).
      content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
    Conflict:
      description: The job has not finished (or did not finish with an image); for pixel classes, also a job that has none (no_pixel_classes).
      content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
    Failed:
      description: The render failed inside the server (not caused by the input).
      content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
    Unauthorized:
      description: This server needs an API key (Authorization Bearer) and the request had none, or one it does not know.
      headers:
        WWW-Authenticate: {schema: {type: string, const: Bearer}}
      content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
    ShuttingDown:
      description: "The server is shutting down (shutting_down), still reading back its stored jobs (recovering), or, with --redis, cannot reach the Redis its jobs live in (unavailable): retry after Retry-After seconds."
      headers:
        Retry-After: {schema: {type: integer, minimum: 1}}
      content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
    RateLimited:
      description: This key (or, without keys, all clients together) is over its request rate (rate_limited); retry after Retry-After seconds.
      headers:
        Retry-After: {schema: {type: integer, minimum: 1}}
      content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
    BodyTimeout:
      description: The body arrived slower than the server's minimum rate (body_timeout); the connection is closed.
      content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
  schemas:
    Scene:
      description: Scene v1, api/scene.schema.json; the copy served at /openapi.json is the whole schema with the server's limits.
      type: object
      required: [camera, objects]
    Error:
      type: object
      additionalProperties: false
      required: [error]
      properties:
        error:
          type: object
          additionalProperties: false
          required: [code, message, path]
          properties:
            code:
              type: string
              description: >-
                A stable machine-readable code: malformed_json, invalid_scene, limit_exceeded,
                invalid_request, bad_request, body_too_large, body_timeout, uri_too_long,
                header_too_large, unsupported_media_type, unauthorized, rate_limited,
                too_many_jobs, too_many_connections, not_found, expired, lost, not_finished, malformed_nff,
                queue_full, shutting_down, recovering, unavailable, no_pixel_classes, method_not_allowed, budget_exceeded,
                wall_time_exceeded, render_failed, storage_failed, internal.
            message: {type: string}
            path:
              type: [string, "null"]
              description: >-
                The JSON path of the offending value ("" for the body itself), for errors about
                a value of the body; null otherwise, malformed JSON included.
            errors:
              type: array
              maxItems: 20
              description: >-
                For a scene refused (invalid_scene, limit_exceeded): every fault found, the
                first being the one of `message` and `path`, in the scene's order, at most 20.
                A scene with three faults is told all three at once.
              items:
                type: object
                additionalProperties: false
                required: [path, message]
                properties:
                  path: {type: string}
                  message: {type: string}
    RayCounts:
      type: object
      required: [primary, shadow, reflection, refraction]
      properties:
        primary: {type: integer, minimum: 0}
        shadow:
          type: integer
          minimum: 0
          description: >-
            Shadow feelers cast. Toward a light that nothing in the scene can occlude none is
            cast; the ray tree still lists that light under `shadow_rays`, unoccluded.
        reflection: {type: integer, minimum: 0}
        refraction: {type: integer, minimum: 0}
    Stats:
      type: object
      required: [rays, terminated, pixels]
      properties:
        rays: {$ref: "#/components/schemas/RayCounts"}
        pixels:
          type: object
          description: "Adaptive sampling's decisions (all 0 for uniform sampling): smooth = the mean of its four corner samples; checked = four more samples inside, which agreed (mean of eight); refined = the mean of the whole max_samples pattern (the corners then probes)."
          required: [smooth, checked, refined]
          properties:
            smooth: {type: integer, minimum: 0}
            checked: {type: integer, minimum: 0}
            refined: {type: integer, minimum: 0}
        terminated:
          type: object
          required: [miss, max_depth, min_weight, total_internal_reflection]
          properties:
            miss: {type: integer, minimum: 0}
            max_depth: {type: integer, minimum: 0}
            min_weight: {type: integer, minimum: 0}
            total_internal_reflection: {type: integer, minimum: 0}
    Warning:
      description: >-
        Something a scene's reader skipped or did not use, the scene rendering without it (a
        degenerate NFF polygon, an OBJ's texture coordinates, an .mtl's texture map): returned
        by POST /v1/validate and in the job's `warnings` (docs/scenes.md, "Warnings").
      type: object
      required: [path, line, message]
      properties:
        path: {type: string, description: "The JSON path of what it concerns (objects[3].file); empty for what is not in the scene (a skipped NFF polygon)."}
        line: {type: [integer, "null"], minimum: 1, description: "The line (1-based) of the file it concerns: the NFF scene, an OBJ or .mtl file, a PLY header."}
        message: {type: string}
    Job:
      description: >-
        A job as the server reports it. The served /openapi.json (and api/openapi.json, which
        is that document for a server with the default settings) has its full schema,
        generated from the server's own type; the fields are in docs/api.md.
      type: object
      required: [id, status, progress, queue_position, timings, stats, error, links]
    RayTree:
      description: The ray tree of one pixel; the full schema is api/raytree.schema.json.
      type: object
      required: [pixel, color, samples]
      properties:
        pixel: {type: array, items: {type: integer}, minItems: 2, maxItems: 2}
        color: {type: array, items: {type: number}, minItems: 3, maxItems: 3}
        samples: {type: array, description: "The samples whose mean is color."}
        probes: {type: array, description: "Adaptive sampling, refined pixels only: the samples near the pixel's four corners (each within a quarter pixel of it, shared with the neighbours), which decided to supersample it and are not part of its colour (empty otherwise: other adaptive pixels list their corners first among samples)."}
