# Configuration of `openapi-python-client generate` for the package (regenerate.sh).
# A stable package name, so the package is `import profeasm_client` whatever the spec's
# title says, and no post hooks: the default hooks call `ruff` from PATH, which CI's venv
# need not have on PATH; formatting the generated code is not needed to run it.
project_name_override: profeasm-client
package_name_override: profeasm_client
post_hooks: []
# ROS 2 bags are binary files: the generator knows binary responses as octet-stream (a File).
# /metrics answers OpenMetrics text, which it knows only as text (a str).
content_type_overrides:
  application/x-mcap: application/octet-stream
  application/openmetrics-text: text/plain
