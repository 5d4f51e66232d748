"""The ProFeaSM fall-prediction service from Python.

`profeasm_client` is the API generated from the service's OpenAPI contract (every endpoint, typed
models). This package adds what generation cannot do, or does clumsily:

* :meth:`Service.upload_log` sends a recording from a CSV log or a ROS 2 bag on disk;
* :meth:`Service.import_motion` and :meth:`Service.import_folder` import Webots `.motion`,
  Choregraphe Python and `.xar` files;
* :meth:`Service.wait_for_job` follows a simulation job without polling (the long-poll
  ``?wait=``), with a progress callback;
* :meth:`Service.predict` (every key of each result, or only the ``fields`` named),
  :meth:`Service.search` and :meth:`Service.repairs` (other sequences of a task predicted to
  stand, lowest ``p_fall`` first) take plain lists.

Every failure of the service is raised as :class:`ProblemError`, which carries its problem
document (RFC 9457).
"""

from .service import JobFailed, ProblemError, Service

__all__ = ["JobFailed", "ProblemError", "Service"]
