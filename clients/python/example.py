"""Render and trace through the generated Python client, the way a course notebook or
another service would call raytree.

    python clients/python/example.py http://127.0.0.1:8080 OUT_DIR

(.ci/run installs clients/python/raytree-client in a virtualenv and runs this against a
server it starts.)"""

import json
import pathlib
import sys
import time

from raytree_client import Client
from raytree_client.api.default import (
    example_get,
    examples_get,
    renders_create,
    renders_get,
    renders_image,
    renders_trace,
    validate_create,
)
from raytree_client.models import Error, Job, RaytreeSceneV1, Sphere
from raytree_client.types import File

base, out = sys.argv[1], pathlib.Path(sys.argv[2])
out.mkdir(parents=True, exist_ok=True)
client = Client(base_url=base, raise_on_unexpected_status=True)

# The example scenes the server offers; take Whitted's, smaller.
names = [e.name for e in examples_get.sync(client=client).examples]
assert "whitted" in names, names
scene = json.loads(example_get.sync_detailed(name="whitted", client=client).content)
scene["camera"]["width"], scene["camera"]["height"] = 80, 60
body = RaytreeSceneV1.from_dict(scene)

# Checked first, then queued, then followed to the end.
valid = validate_create.sync(client=client, body=body)
assert valid.width == 80 and valid.height == 60, valid
job = renders_create.sync(client=client, body=body, cache=False)
assert isinstance(job, Job), job
deadline = time.time() + 60
while job.status.value not in ("done", "failed", "cancelled"):
    assert time.time() < deadline, f"job {job.id} still {job.status.value}"
    time.sleep(0.05)
    job = renders_get.sync(job.id, client=client)
assert job.status.value == "done", job
print(f"job {job.id}: {job.stats.rays.primary} primary rays, {job.stats.rays.shadow} shadow rays")

# The image: a File whose payload is the PNG's bytes.
image = renders_image.sync(job.id, client=client)
assert isinstance(image, File), image
png = image.payload.read()
assert png.startswith(b"\x89PNG\r\n\x1a\n"), png[:16]
(out / "python-client.png").write_bytes(png)

# The ray tree of the middle pixel: what its primary ray hit.
tree = renders_trace.sync(job.id, client=client, x=40, y=30)
root = tree.samples[0].ray
hit = root.hit
print(f"pixel (40, 30): primary ray hit {hit.material if hit else 'nothing'}, colour {tree.color}")
assert tree.pixel == [40, 30]

# A refused scene comes back as the error shape, with its JSON path.
scene["camera"]["fov_y"] = 200
bad = renders_create.sync_detailed(client=client, body=RaytreeSceneV1.from_dict(scene))
assert bad.status_code == 422 and isinstance(bad.parsed, Error), bad
assert bad.parsed.error.path == "camera.fov_y", bad.parsed
# The scene's objects read back as classes named for what they are.
assert any(isinstance(o, Sphere) for o in body.objects), [type(o).__name__ for o in body.objects]
print("python client: render, image, trace and a refusal all as expected")
