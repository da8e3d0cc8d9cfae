# openapi-python-client's configuration (clients/python/generate.sh).
# The PNG answers as bytes: the generator types application/octet-stream answers as a File
# (`.payload`), and leaves image/png ones untyped, which a client raising on unexpected
# statuses then refuses even at 200.
content_type_overrides:
  image/png: application/octet-stream
# Classes named by their schemas' titles (Sphere, PointLight), not prefixed by where they sit.
use_path_prefixes_for_title_model_names: false
