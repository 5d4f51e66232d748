openapi: 3.1.0
info:
  title: ProFeaSM fall-prediction service
  version: 0.1.0
  summary: Predicts whether a NAO falls while executing a sequence of motion primitives.
  description: |
    An implementation of **ProFeaSM** (Tay, Chen & Veloso 2014) as a web service. Before a
    new sequence of motion primitives is executed, it predicts whether the NAO falls doing so.
    The prediction works from body angles (the torso's angle X and angle Y) recorded while
    the robot executed each primitive on its own and each interpolation between two
    primitives. No full sequence needs to be executed.

    The workflow:

    1. Register a robot (`POST /v1/robots`) with its model and its sensor sample rate (and,
       for simulation, its initial pose, velocity fraction and interpolation profile).
    2. Register its motion primitives (`POST /v1/robots/{robot}/primitives`), each with
       labels (such as the emotion or word it expresses) and, optionally, keyframes.
    3. Upload recordings (`POST /v1/robots/{robot}/recordings`). There are three kinds:
       `single` (the primitive executed from the initial pose), `start_single` (the
       primitive executed from its own first keyframe) and `interpolation` (the motion from
       the last keyframe of `from` to the first keyframe of `to`). A key may be recorded
       several times (iterations). The prediction then uses the iteration closest to the
       median of all of them. `GET /v1/robots/{robot}/coverage` shows what is still missing.
       Instead of uploading them, recordings of `nao-h25` and `nao-h21` robots can be
       simulated (`POST /v1/robots/{robot}/simulations`, see Simulation below).
    4. Ask for predictions (`POST /v1/robots/{robot}/predictions`). Give explicit sequences,
       or have the service generate every sequence that expresses a set of labels.
    5. Optionally, record trials (`/v1/robots/{robot}/trials`): what happened when a whole
       sequence was executed, on a real robot or in the simulator, to compare predictions
       with.
    6. Optionally, evaluate (`POST /v1/robots/{robot}/evaluations`): run ProFeaSM over the
       robot's trials for several inertial multipliers, get precision and recall for each
       and the multiplier to use for a target recall.
    7. Optionally, run the paper's charades experiment on the robot's library
       (`POST /v1/robots/{robot}/experiments`): it simulates what ProFeaSM needs and the
       trials that give the truth, and evaluates, in the background.

    ## Simulation

    The service contains a physics simulation of NAO V4.0 (H25 and H21) built on the
    rapier physics engine. It executes a primitive's keyframes from the robot's
    `initial_pose` (StandInit when null), moving each joint at no more than
    `velocity_fraction` of its maximum velocity with the robot's `interpolation` profile,
    and samples the torso's
    body angles at the robot's `sample_rate_hz` the way NAO's inertial unit reports them.
    Every iteration is perturbed (servo gains, friction, initial joint angles, sensor noise)
    from its own seed, so iterations differ, and the same seed gives the same trace on the
    same build and machine. Robots of model `other` cannot be simulated.

    `POST /v1/robots/{robot}/simulations` does not simulate in the request: it queues jobs
    and answers 202. Jobs are stored in the SQLite database and run in the background by a
    pool of workers, oldest first. Each finished iteration is stored together with the
    job's progress in one transaction, so `GET /v1/jobs/{id}` shows how far a job is.
    Simulated recordings get `source: simulated` and their iteration's `seed`; a `sequence`
    job stores a trial per iteration instead. A graceful shutdown puts running jobs back in
    the queue, and jobs left running by a crashed process are re-queued, by any process on the
    same database, once their lease expires (`--lease-seconds`, 30 by default). Either
    way they resume from their completed iterations: no finished iteration is lost or
    repeated. `DELETE /v1/jobs/{id}` cancels a job. A prediction can queue the simulations
    it lacks itself (`missing: simulate`).

    ## Authentication

    If the server is started with `PROFEASM_TOKEN` set, every `/v1` request must carry
    `Authorization: Bearer <token>`. A request without a valid token gets 401 with
    `WWW-Authenticate: Bearer`. If the variable is not set, no authentication is needed.
    `/healthz`, `/readyz`, `/metrics`, `/openapi.yaml` and `/docs` are always open.

    The web page (`GET /`, tag `web`) asks a browser for the token once (`/login`) and keeps
    a session cookie for the rest of the browser session. The cookie admits GET and HEAD
    requests only, to the pages and to `/v1` alike; everything else needs the bearer token.

    ## Request ids

    Every response carries `X-Request-Id`. A request that brings its own `X-Request-Id`
    (1 to 64 characters of `A-Z`, `a-z`, `0-9`, `-`, `_`, `.` and `:`) gets it back;
    otherwise the server makes one. Every log line the server writes while handling the
    request carries the same id (`request_id`), so a client can quote it when reporting a
    problem.

    ## Compression, caching and browsers

    Answers are compressed (gzip or br) when the request's `Accept-Encoding` allows. A
    request body may be sent with `Content-Encoding: gzip`; the body limit
    (`PROFEASM_MAX_BODY_BYTES`) counts it decompressed, so a body that inflates past it gets
    413, and any other encoding gets 415. `/openapi.yaml` and the `plot.svg` figures carry
    an `ETag`; sent back in `If-None-Match`, it gets 304 while the body is unchanged.
    Browser pages may call the API only from the origins the server is started with
    (`--cors-origin`, `PROFEASM_CORS_ORIGINS`); by default none is allowed. Preflights are
    answered without a token.

    ## Paging

    List endpoints take `?limit=N&cursor=C`. `limit` defaults to 100 and may be 1 to 1000.
    The answer is `{"items": [...], "next_cursor": string|null}`. Pass `next_cursor` back as
    `cursor` to get the next page; `null` means this was the last page. Cursors are opaque.
    A `limit` out of range or a cursor this server did not issue gives 400. Items come in
    creation order. Unknown query parameters are also refused with 400.

    ## Errors

    Every error is an RFC 9457 problem document (`application/problem+json`) with `type`,
    `title`, `status` and `detail`. `type` is `urn:profeasm:problem:<slug>`. For most errors
    the slug is the status's reason phrase in kebab case (for example
    `urn:profeasm:problem:not-found` or `urn:profeasm:problem:payload-too-large`). Three 422
    cases have their own slug and an extension member:

    * `urn:profeasm:problem:invalid-input`: the input parsed but breaks a rule. `errors`
      lists every offending field as `{pointer, detail}`. `pointer` is a JSON Pointer into
      the request body, such as `/sequences/0/2`. For CSV uploads the query parameters
      count as top-level members (`/primitive`), and a fault in the file's contents has
      the empty pointer `""` (the whole body).
    * `urn:profeasm:problem:missing-recordings`: a prediction (or an evaluation) needs
      recordings the robot does not have (and `missing` is not `simulate`). `missing` lists
      every missing key as a RecordingKey.
    * `urn:profeasm:problem:several-motions`: an imported file holds several motions (or a
      ROS 2 bag several IMU topics) and the request did not choose one (`timeline`, `part`,
      `topic`). `candidates` describes each.

    A JSON body that fails to deserialize gets a 422 with type
    `urn:profeasm:problem:unprocessable-entity` and no `errors` member; its `detail` says
    where (`at params.axis: …`). This covers unknown fields, missing required fields, wrong
    types (null included: a member takes null only where its schema says so), numbers out
    of range (`1e999`), invalid names and unknown enum values. Malformed JSON gets 400, and
    so do query parameters sent with a JSON body (they serve only file uploads).

    Requests that match no route get 404 (`urn:profeasm:problem:not-found`). A known path
    called with a method it does not serve gets 405
    (`urn:profeasm:problem:method-not-allowed`). A 500 response never reveals its cause;
    the cause goes to the server's log.

    ## Limits

    Request bodies may be at most 16 MiB by default (`PROFEASM_MAX_BODY_BYTES` changes
    this). A larger body gets 413.

    ## Names

    Robot and primitive names are 1 to 64 characters of `A-Z`, `a-z`, `0-9`, `_` and `-`.
    They can therefore be used in paths and CSV cells without escaping.
tags:
  - name: robots
    description: Robots, each with a model and the sample rate of its body-angle sensor.
  - name: primitives
    description: A robot's motion primitives, with labels and optional keyframes.
  - name: recordings
    description: Recorded body-angle traces of single primitives and interpolations, and their coverage.
  - name: predictions
    description: Fall predictions for sequences of primitives.
  - name: simulations
    description: Simulated recordings and trials, queued as jobs.
  - name: jobs
    description: Simulation jobs, their progress and their cancellation.
  - name: trials
    description: Outcomes of whole sequences executed on a robot or in the simulator.
  - name: evaluations
    description: Precision and recall of the predictions against a robot's trials, per inertial multiplier, stored.
  - name: experiments
    description: The paper's charades experiment run on a robot's own library in the background, with progress and a report.
  - name: meta
    description: Health, metrics and this contract.
  - name: web
    description: The web page for people, server-rendered HTML.
paths:
  /:
    get:
      tags: [web]
      summary: See the robots in a browser
      operationId: getWebRobots
      description: |
        The web page's first page: every robot, a page at a time, each a link to its own
        page. Server-rendered HTML that loads nothing from elsewhere. With a token configured,
        a browser without the session cookie is sent to `/login` (303); a program may send the
        bearer token instead.
      security:
        - bearer: []
        - {}
      parameters:
        - name: limit
          in: query
          schema: {type: integer, minimum: 1, maximum: 1000, default: 100}
        - name: cursor
          in: query
          schema: {type: string}
      responses:
        '200':
          $ref: '#/components/responses/WebPage'
        '303':
          $ref: '#/components/responses/ToLogin'
        '400':
          $ref: '#/components/responses/WebBadRequest'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/WebServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /robots/{robot}:
    get:
      tags: [web]
      summary: See one robot in a browser
      operationId: getWebRobot
      description: |
        One robot at a glance: its library; the coverage matrix of the |P|(|P|+1) recordings
        ProFeaSM needs (the initial pose's row holds each `single_P`, the diagonal each
        `startSingle_P`, row P and column Q `interpolation_{P,Q}`; each cell recorded with its
        iterations, queued, or missing); every unfinished job and the latest 20 others; the
        trials' tally and the latest 20; the latest 20 evaluations and the Fig. 3 curve of one
        (`evaluation`, by default the latest); the latest 20 experiments with their stage,
        progress and findings; and forms to predict a sequence or search. Its script follows
        `GET /v1/robots/{robot}/jobs/events` (and, while an experiment is unfinished, the page
        every 3 s) and swaps in the sections a change touches, fetched again from this page.
      security:
        - bearer: []
        - {}
      parameters:
        - $ref: '#/components/parameters/Robot'
        - name: evaluation
          in: query
          description: The evaluation whose Fig. 3 the page shows.
          schema: {type: integer}
      responses:
        '200':
          $ref: '#/components/responses/WebPage'
        '303':
          $ref: '#/components/responses/ToLogin'
        '400':
          $ref: '#/components/responses/WebBadRequest'
        '404':
          $ref: '#/components/responses/WebNotFound'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/WebServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /robots/{robot}/sequence:
    get:
      tags: [web]
      summary: Predict one sequence in a browser
      operationId: getWebSequence
      description: |
        The prediction of one sequence (as `POST /v1/robots/{robot}/predictions` with the
        paper's parameters, `inertial_multiplier` if given, and missing recordings refused)
        with its Fig. 2 (`GET /v1/robots/{robot}/predictions/plot.svg`, the first unsafe
        segment marked): `p_fall` coloured from green to red, `unsure`, whether it is
        calibrated, where and when it falls, and for a falling sequence its repairs (as
        `POST /v1/robots/{robot}/repairs` answers them), each linking to its own prediction.
        Without `sequence`, the form alone. What the prediction refuses (unknown primitives, missing recordings,
        a multiplier out of range) is shown on the page, with the status the API gives it.
      security:
        - bearer: []
        - {}
      parameters:
        - $ref: '#/components/parameters/Robot'
        - name: sequence
          in: query
          description: Primitive names, comma-separated.
          schema: {type: string}
          example: wave,shrug
        - name: inertial_multiplier
          in: query
          description: Empty or absent for the paper's value.
          schema: {type: string}
      responses:
        '200':
          $ref: '#/components/responses/WebPage'
        '303':
          $ref: '#/components/responses/ToLogin'
        '400':
          $ref: '#/components/responses/WebBadRequest'
        '404':
          $ref: '#/components/responses/WebNotFound'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '422':
          $ref: '#/components/responses/WebRefused'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/WebServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /robots/{robot}/search:
    get:
      tags: [web]
      summary: Search for the safest sequences in a browser
      operationId: getWebSearch
      description: |
        The sequences that stand for a task, lowest peak first (as
        `POST /v1/robots/{robot}/searches` with the default budget), each a link to its
        prediction page. Without `labels`, the form alone; what the search refuses is shown
        on the page, with the status the API gives it.
      security:
        - bearer: []
        - {}
      parameters:
        - $ref: '#/components/parameters/Robot'
        - name: labels
          in: query
          description: Labels, comma-separated.
          schema: {type: string}
          example: angry,sad,surprised
        - name: order
          in: query
          description: '`fixed` keeps the labels in the given order; anything else is any order.'
          schema: {type: string}
        - name: k
          in: query
          description: How many sequences; empty or absent for the default.
          schema: {type: string}
        - name: inertial_multiplier
          in: query
          description: Empty or absent for the paper's value.
          schema: {type: string}
      responses:
        '200':
          $ref: '#/components/responses/WebPage'
        '303':
          $ref: '#/components/responses/ToLogin'
        '400':
          $ref: '#/components/responses/WebBadRequest'
        '404':
          $ref: '#/components/responses/WebNotFound'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '422':
          $ref: '#/components/responses/WebRefused'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/WebServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /login:
    get:
      tags: [web]
      summary: Get the web page's login form
      operationId: getWebLogin
      description: |
        A token field for a server with a token; without one, a link on. `next` is where to
        go afterwards (a path of this site; anything else is `/`).
      parameters:
        - name: next
          in: query
          schema: {type: string}
      responses:
        '200':
          $ref: '#/components/responses/WebPage'
        '400':
          $ref: '#/components/responses/BadRequest'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
    post:
      tags: [web]
      summary: Log the browser in with the token
      operationId: logInWeb
      description: |
        The right token gets a session cookie (`profeasm_session`: `HttpOnly`,
        `SameSite=Strict`, no expiry, so it ends with the browser session; it holds the
        token's SHA-256, not the token) and a 303 to `next`. The cookie admits the browser's
        GET and HEAD requests only, to the pages and `/v1` alike, so that the page can load
        its figures and job stream; anything that changes data still needs the bearer token.
        A wrong token gets the form again with 401.
      requestBody:
        required: true
        content:
          application/x-www-form-urlencoded:
            schema:
              type: object
              required: [token]
              properties:
                token: {type: string}
                next: {type: string}
      responses:
        '303':
          description: Logged in (or no token is needed); on to `next`.
          headers:
            Location:
              schema: {type: string}
            Set-Cookie:
              schema: {type: string}
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          description: Not this service's token; the form again.
          content:
            text/html:
              schema: {type: string}
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/UnprocessableEntity'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /logout:
    post:
      tags: [web]
      summary: End the browser's session
      operationId: logOutWeb
      description: Clears the session cookie and sends the browser to `/login`.
      responses:
        '303':
          description: Logged out.
          headers:
            Location:
              schema: {type: string}
            Set-Cookie:
              schema: {type: string}
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /healthz:
    get:
      tags: [meta]
      summary: Check that the service and its database answer
      operationId: getHealth
      description: Answers 200 when the service runs and its database answers a query. It needs no token.
      responses:
        '200':
          description: The service is up and its database answers.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Health'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /readyz:
    get:
      tags: [meta]
      summary: Check that the service can do its work
      operationId: getReadiness
      description: |
        Answers 200 when the database takes writes (a real write, which takes the write lock
        and commits within 2 s), every migration of this build is applied, and every
        simulation worker that was started still runs; 503 with the same body otherwise. It
        needs no token. Unlike `/healthz`, it fails while a stalled transaction holds the
        write lock.
      responses:
        '200':
          description: The service can do its work.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Readiness'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          description: |
            Something the service needs is not there (the body says what), or the check
            itself took longer than the request timeout (a problem document then).
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Readiness'
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /openapi.yaml:
    get:
      tags: [meta]
      summary: Get this OpenAPI document
      operationId: getOpenApi
      description: Serves this document, as compiled into the server. It needs no token. Its `ETag` lets a client ask again with `If-None-Match` and get 304 while it is unchanged.
      parameters:
        - $ref: '#/components/parameters/IfNoneMatch'
      responses:
        '200':
          description: The OpenAPI 3.1 contract of the service (this document).
          headers:
            ETag:
              $ref: '#/components/headers/ETag'
          content:
            application/yaml: {}
        '304':
          $ref: '#/components/responses/NotModified'
  /docs:
    get:
      tags: [meta]
      summary: Read the API reference in a browser
      operationId: getDocs
      description: |
        This document rendered by Swagger UI, which the server carries (a vendored copy), so
        the page works offline and fetches nothing from elsewhere. Requests made from the
        page's "Try it out" need the token when the server has one (Authorize). It needs no
        token itself.
      parameters:
        - $ref: '#/components/parameters/IfNoneMatch'
      responses:
        '200':
          description: The reference page.
          headers:
            ETag:
              $ref: '#/components/headers/ETag'
          content:
            text/html:
              schema:
                type: string
        '304':
          $ref: '#/components/responses/NotModified'
  /docs/{asset}:
    get:
      tags: [meta]
      summary: Get a file of the API reference page
      operationId: getDocsAsset
      description: The Swagger UI files `/docs` loads. Any other name is 404.
      parameters:
        - name: asset
          in: path
          required: true
          schema:
            type: string
            enum: [swagger-ui-bundle.js, swagger-ui.css]
        - $ref: '#/components/parameters/IfNoneMatch'
      responses:
        '200':
          description: The file.
          headers:
            ETag:
              $ref: '#/components/headers/ETag'
          content:
            text/javascript:
              schema:
                type: string
            text/css:
              schema:
                type: string
        '304':
          $ref: '#/components/responses/NotModified'
        '404':
          $ref: '#/components/responses/NotFound'
  /metrics:
    get:
      tags: [meta]
      summary: Get the service's metrics for Prometheus
      operationId: getMetrics
      description: |
        The OpenMetrics 1.0 text format (`application/openmetrics-text; version=1.0.0`,
        which Prometheus scrapes; the last line is `# EOF`), written by the
        `prometheus-client` crate. It needs no token, and it names route templates, never
        concrete paths or bodies. Series: `profeasm_http_requests_total{route,method,status}`
        (counter), `profeasm_http_request_duration_seconds{route,method}` (histogram, from
        the request to the response head, buckets from 1 ms to 10 s),
        `profeasm_predicted_sequences_total` and `profeasm_prediction_batches_total`
        (counters), `profeasm_simulation_real_time_factor` (histogram of simulated seconds
        per wall second over each simulation iteration this process's workers finished,
        buckets from 0.25 to 512), `profeasm_job_duration_seconds{kind,outcome}` (histogram
        of the time from this process's claim of a simulation job to its end as succeeded,
        failed or cancelled, buckets from 0.1 s to 1 h), and, read from the database at each
        scrape, `profeasm_jobs{status}` (gauge: the simulation jobs in the database, every
        status; `status="queued"` is the queue's depth) and
        `profeasm_jobs_oldest_queued_age_seconds` (gauge: since the oldest queued job was
        created, 0 when none is queued), then the library cache's
        `profeasm_library_cache_keys_total{source}` (counter; `cache` or `database`),
        `profeasm_library_cache_bytes` and `profeasm_library_cache_robots` (gauges).
        Requests that match no route share the route label `unmatched`. Counters and
        histograms start at zero when the process starts.
      responses:
        '200':
          description: The metrics, one sample a line.
          content:
            application/openmetrics-text:
              schema:
                type: string
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /v1/robots:
    post:
      tags: [robots]
      summary: Register a robot
      operationId: createRobot
      security:
        - bearer: []
        - {}
      description: |
        Registers a robot under a unique name. Every recording of the robot must be sampled
        at `sample_rate_hz`. The `model` decides which joint table keyframes are checked
        against; `other` has no table, and the simulator cannot simulate it.

        Three optional fields configure the simulation:
        * `initial_pose` (joint name → angle in radians) is the pose every execution starts
          from. Joints it does not name take their StandInit angle; omitted or null means
          StandInit. It is checked like a keyframe's joints: on `nao-h25` and `nao-h21` every
          joint must be known to the model and within its limits (the 422 names the joint
          and the limits, at `/initial_pose/<joint>`), and `LHipYawPitch` and `RHipYawPitch`
          must agree if both are named. On `other`, joint names must follow the name rule.
        * `velocity_fraction` (default 0.7, the paper's value for simulation) is the share
          of each joint's maximum velocity a move may use; it must be above 0 and at most 1.
        * `interpolation` (default `linear`) is how joint targets move between keyframes:
          at constant speed, or with the `minimum_jerk` profile.

        All violations are reported together.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/NewRobot'
      parameters:
        - $ref: '#/components/parameters/IdempotencyKey'
      responses:
        '201':
          description: The robot was created.
          headers:
            Location:
              $ref: '#/components/headers/Location'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Robot'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '409':
          $ref: '#/components/responses/Conflict'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/UnprocessableEntity'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '507':
          $ref: '#/components/responses/InsufficientStorage'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
    get:
      tags: [robots]
      summary: List robots
      operationId: listRobots
      security:
        - bearer: []
        - {}
      description: Lists the registered robots, in creation order.
      parameters:
        - $ref: '#/components/parameters/Limit'
        - $ref: '#/components/parameters/Cursor'
      responses:
        '200':
          description: One page of robots, in creation order.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/RobotPage'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /v1/robots/{robot}:
    parameters:
      - $ref: '#/components/parameters/Robot'
    get:
      tags: [robots]
      summary: Get a robot
      operationId: getRobot
      security:
        - bearer: []
        - {}
      description: Gets a robot by its name, with its simulation settings.
      responses:
        '200':
          description: The robot.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Robot'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
    delete:
      tags: [robots]
      summary: Delete a robot and everything recorded for it
      operationId: deleteRobot
      security:
        - bearer: []
        - {}
      description: |
        Deletes the robot. The delete cascades to all of its primitives, recordings, jobs,
        trials and evaluations. A job of the robot that is running stops without storing
        anything more.
      responses:
        '204':
          description: The robot, its primitives, recordings, jobs, trials and evaluations are gone.
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '507':
          $ref: '#/components/responses/InsufficientStorage'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /v1/robots/{robot}/primitives:
    parameters:
      - $ref: '#/components/parameters/Robot'
    post:
      tags: [primitives]
      summary: Register a motion primitive
      operationId: createPrimitive
      security:
        - bearer: []
        - {}
      description: |
        Registers a motion primitive of the robot. The name must be unique within the robot.
        Predictions use `labels`: `generate` picks one primitive per requested label.

        The body is either JSON (a NewPrimitive) or a keyframe file exported by the tools NAO
        users already have, with the name and labels in the query string:

        * `text/x-webots-motion`: a Webots `.motion` file. One keyframe per pose; the first
          keyframe's `duration_s` is the first pose's time, every later one the time since
          the pose before. Times are `M:S:MS`, `S:MS` or `MS` where the last field is whole
          milliseconds (it may exceed 999) and must strictly increase. `*` means "no value
          for this joint in this pose": the joint is left out of that keyframe, so it keeps
          its previous angle. The first empty line ends the file. Pose names may repeat.
          Webots' NAO has eight finger motors per hand instead of `LHand`/`RHand`: the
          columns `LPhalanx1`…`LPhalanx8` become `LHand` (their mean), likewise for the right.
        * `text/x-choregraphe-python`: Choregraphe's "simplified" (`angleInterpolation`,
          keys are angles) or "bezier" (`angleInterpolationBezier`, keys are
          `[angle, [type, dTime, dAngle], [type, dTime, dAngle]]`) Python export. The file is
          never executed: a tokenizer reads the `names.append`, `times.append` and
          `keys.append` calls and ignores every other statement. Each joint has its own
          times; the keyframes are at the union of all joints' times, and a joint appears in
          a keyframe when the time is within its own first and last key, valued by its curve
          (piecewise linear for the simplified export, the Bézier curve for the bezier one).
          `\n`, `\r\n` and a lone `\r` each end a line. A file may hold several exports, each
          in its own function (`def happy():`) or starting with new lists (a second
          `names = list()`): `part` chooses one.
        * `application/x-choregraphe-xar`: a Choregraphe `behavior.xar` (or `.anim`) timeline.
          The motion is its timeline with unmuted curve keys; where several have them,
          `timeline` chooses one. Frames become seconds by the timeline's `fps` from its
          `start_frame`; degree curves become radians; keys without tangents get
          Choregraphe's automatic Bézier tangents. Ragged curves merge as above.

        A file with several motions and no `timeline` or `part` (or one that picks none, or
        several) gets 422 `urn:profeasm:problem:several-motions`, whose `candidates` describe
        every motion of the file.

        A file import fits the file to the robot's model: angles past a joint's limits are
        set to the limit (listed unless within 1e-6 rad of it), and `RHipYawPitch` takes `LHipYawPitch`'s angle when they differ
        (one motor). The answer's `import.clamps` lists every such change. Joints of the
        NAO that the model lacks (the H21's wrists and hands) are left out and listed in
        `import.dropped_joints`. A joint no NAO has gets 422 naming it. A file that does not
        parse gets 422 whose `errors[0].detail` names the line and what is wrong. Files must
        be UTF-8. The query parameters play the JSON body's part, so a missing or invalid
        `name` or an unknown parameter gets 422.

        `keyframes` may be omitted (or null) for a primitive that only exists through its
        recordings. If keyframes are given, there must be between 1 and 10000 of them. Each
        `duration_s` must be above 0 and at most 600; the first one may also be 0, which
        means as fast as the robot's `velocity_fraction` allows. On `nao-h25` and `nao-h21` robots,
        every joint must be known to the model and every angle (in radians) must be within
        the joint's limits. `LHipYawPitch` and `RHipYawPitch` are one motor, so if both are
        named they must have the same angle. On `other` robots, joint names must follow the
        name rule and angles must be finite. All violations are reported together.
      parameters:
        - $ref: '#/components/parameters/IdempotencyKey'
        - name: name
          in: query
          required: false
          description: 'File imports only (required there): the name of the new primitive.'
          schema:
            $ref: '#/components/schemas/Name'
        - name: labels
          in: query
          required: false
          description: 'File imports only: the labels, separated by commas.'
          schema:
            type: string
          example: sad,slow
        - name: timeline
          in: query
          required: false
          description: 'A `.xar` with several motion timelines only: which one, as its 1-based index in document order, the name of its box, or a path of box names ending at it (`Parent/Child`). An index is read as an index first.'
          schema:
            type: string
            minLength: 1
          example: Wave
        - name: part
          in: query
          required: false
          description: 'A Choregraphe Python file with several exports only: which one, as its 1-based index in file order or the name of its function.'
          schema:
            type: string
            minLength: 1
          example: happy
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/NewPrimitive'
          text/x-webots-motion:
            schema:
              type: string
            example: |
              #WEBOTS_MOTION,V1.0,RShoulderPitch,RShoulderRoll
              00:00:000,Pose1,-1.5,0
              00:00:040,Pose2,-1.5,0.1
              00:01:000,Pose3,1.4,*
          text/x-choregraphe-python:
            schema:
              type: string
            example: |
              # Choregraphe simplified export in Python.
              names = list()
              times = list()
              keys = list()
              names.append("HeadYaw")
              times.append([0.4, 1.2])
              keys.append([0.3, -0.3])
          application/x-choregraphe-xar:
            schema:
              type: string
      responses:
        '201':
          description: The primitive was created.
          headers:
            Location:
              $ref: '#/components/headers/Location'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Primitive'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          $ref: '#/components/responses/Conflict'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/UnprocessableEntity'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '507':
          $ref: '#/components/responses/InsufficientStorage'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
    get:
      tags: [primitives]
      summary: List a robot's primitives
      operationId: listPrimitives
      security:
        - bearer: []
        - {}
      description: Lists the robot's primitives with their labels and keyframes, in creation order.
      parameters:
        - $ref: '#/components/parameters/Limit'
        - $ref: '#/components/parameters/Cursor'
      responses:
        '200':
          description: One page of primitives, in creation order.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/PrimitivePage'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /v1/robots/{robot}/primitives/{primitive}:
    parameters:
      - $ref: '#/components/parameters/Robot'
      - $ref: '#/components/parameters/Primitive'
    get:
      tags: [primitives]
      summary: Get a primitive
      operationId: getPrimitive
      security:
        - bearer: []
        - {}
      description: Gets one primitive of the robot by its name.
      responses:
        '200':
          description: The primitive.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Primitive'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
    delete:
      tags: [primitives]
      summary: Delete a primitive and its recordings
      operationId: deletePrimitive
      security:
        - bearer: []
        - {}
      description: |
        Deletes the primitive. The delete cascades to every recording that involves it:
        its `single` and `start_single` recordings and every interpolation from or to it.
        Trials that name it are kept. Queued or running jobs that execute it are not
        cancelled; they fail.
      responses:
        '204':
          description: The primitive and every recording involving it are gone.
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '507':
          $ref: '#/components/responses/InsufficientStorage'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /v1/robots/{robot}/primitives/{primitive}.motion:
    parameters:
      - $ref: '#/components/parameters/Robot'
      - $ref: '#/components/parameters/Primitive'
    get:
      tags: [primitives]
      summary: Export a primitive as a Webots motion file
      operationId: exportPrimitiveMotion
      security:
        - bearer: []
        - {}
      description: |
        Writes the primitive's keyframes as a Webots `.motion` file: one pose per keyframe at
        the running sum of the durations, rounded to whole milliseconds (a pose that would
        land on the millisecond of the one before is put 1 ms after it). Joints a keyframe
        does not name are `*`. `LHand`/`RHand` are written as the eight `LPhalanx`/`RPhalanx`
        columns of Webots' NAO. Importing the file gives the same keyframes back whenever
        the durations are whole milliseconds, which every imported Webots file has. A
        primitive without keyframes gets 409. The path serves only GET (and HEAD); other
        methods get 405 with `Allow: GET,HEAD`.
      responses:
        '200':
          description: The motion file.
          headers:
            Content-Disposition:
              description: '`attachment; filename="<name>.motion"`'
              schema:
                type: string
          content:
            text/x-webots-motion:
              schema:
                type: string
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          $ref: '#/components/responses/Conflict'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /v1/robots/{robot}/recordings:
    parameters:
      - $ref: '#/components/parameters/Robot'
    post:
      tags: [recordings]
      summary: Upload one iteration of a recording
      operationId: uploadRecording
      security:
        - bearer: []
        - {}
      description: |
        Stores body angles recorded during one execution of a primitive or an interpolation.
        The new recording is numbered as the next iteration of its key: the previous highest
        iteration for that key plus 1, starting at 1. The answer is the summary without the
        samples.

        There are three body formats:

        * `application/json`: a RecordingUpload. Query parameters are refused (400).
        * `text/csv`: a body-angle log, such as one polled from the robot's ALMemory. The
          header names the columns, in any order: the time in seconds (`t`, `time`, `Time`
          or `timestamp`) or in milliseconds (`t_ms` or `DCM/Time`), angle X (`angle_x`,
          `AngleX`, `AngX` or `Device/SubDeviceList/InertialSensor/AngleX/Sensor/Value`)
          and angle Y (the same with Y). Other columns (accelerometer, gyroscope…) are
          ignored, and a leading index column (an empty first header cell, `index` or
          `Unnamed: 0`, as pandas writes) is accepted. Every row has as many cells as the
          header; times strictly increase; blank lines are skipped. The file is CSV as
          spreadsheets write it: an optional UTF-8 byte-order mark, quoted cells and headers,
          `\n` or `\r\n` line ends, and cells separated by `,`, `;` or a tab (`delimiter`, or
          else the header's most frequent of them outside quotes); with `;` or a tab, decimals
          may be written with a comma (`0,25`). Times count from the
          first row. When every step is the robot's sample period (within 1 µs) the rows
          are the samples. Otherwise the log is resampled by linear interpolation at
          k / `sample_rate_hz` for k = 0, 1, … up to the last row's time. A log whose median
          step is over 1 s is refused as probably milliseconds in a seconds column. Errors
          name the line (and the column). The target goes into the query parameters `kind`,
          `primitive`, `from`, `to` and `sample_rate_hz`. The file must be UTF-8.
        * `application/x-mcap`: a ROS 2 bag in MCAP (rosbag2's default storage; zstd, lz4 or
          uncompressed chunks) with a `sensor_msgs/msg/Imu` topic in CDR, such as
          naoqi_driver's `/imu/torso`. Each message's orientation (IMU frame to a z-up,
          gravity-aligned frame) becomes AngleX = atan2(R21, R22) and
          AngleY = atan2(−R20, √(R21² + R22²)) of its rotation matrix R: roll and pitch, yaw
          ignored, AngleY > 0 leaning forward. Messages are timed by their header stamps (by
          their log times when every stamp is zero), sorted, and resampled as CSV logs are.
          With several IMU topics, `topic` chooses one; without it the answer is 422
          `urn:profeasm:problem:several-motions` listing them. A message whose orientation is
          not given (covariance −1), not a unit quaternion or not plain CDR is refused, by
          its number. The target goes into the query as for CSV.

        Any other `Content-Type` gets 415. A `single` or `start_single` recording names
        `primitive`; an `interpolation` names `from` and `to`, which must be two different
        primitives. Naming fields of the other kind is an error. All named primitives must
        exist (otherwise 422, not 404). If `sample_rate_hz` is given, it must equal the
        robot's rate. `angle_x` and `angle_y` must have equal lengths of 1 to 1000000 finite
        samples. Angles are in radians.

        In CSV and bag uploads the query string plays the JSON body's part, so one that does not
        deserialize (a missing or unknown `kind`, an invalid name, an unknown parameter)
        gets 422 like a JSON body would.
      parameters:
        - $ref: '#/components/parameters/IdempotencyKey'
        - name: kind
          in: query
          required: false
          description: 'CSV and bag uploads only (required there): what kind of recording this is.'
          schema:
            $ref: '#/components/schemas/RecordingKind'
        - name: primitive
          in: query
          required: false
          description: 'CSV and bag uploads only: the primitive of a `single` or `start_single` recording.'
          schema:
            $ref: '#/components/schemas/Name'
        - name: from
          in: query
          required: false
          description: 'CSV and bag uploads only: the primitive an `interpolation` starts from.'
          schema:
            $ref: '#/components/schemas/Name'
        - name: to
          in: query
          required: false
          description: 'CSV and bag uploads only: the primitive an `interpolation` leads into.'
          schema:
            $ref: '#/components/schemas/Name'
        - name: sample_rate_hz
          in: query
          required: false
          description: "CSV and bag uploads only: the recording's sample rate. If given, it must equal the robot's."
          schema:
            type: number
            exclusiveMinimum: 0
        - name: delimiter
          in: query
          required: false
          description: 'CSV uploads only: the cells'' separator, `tab` for a tab; without it, the header''s most frequent of `,` `;` and tab (outside quotes) is taken.'
          schema:
            type: string
            enum: [',', ';', tab]
        - name: topic
          in: query
          required: false
          description: 'Bag uploads only: the IMU topic to read when the bag has several, by name or 1-based index.'
          schema:
            type: string
            minLength: 1
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/RecordingUpload'
          text/csv:
            schema:
              type: string
              description: |
                A body-angle log with a time column and angle X and Y columns (see above),
                one row per sample.
            example: |
              t,angle_x,angle_y
              0.00,0.012,-0.031
              0.01,0.013,-0.030
              0.02,0.015,-0.028
          application/x-mcap:
            schema:
              type: string
              format: binary
              description: A ROS 2 bag in MCAP with a `sensor_msgs/msg/Imu` topic (see above).
      responses:
        '201':
          description: |
            The recording was stored as the next iteration of its key. Its `warnings` say
            what the caller should know about the samples: a `single` or `start_single`
            recording whose angle passes the default fall threshold (1 rad on angle Y,
            predictions' `fallen_threshold` and `axis` defaults) is stored, as it may be what
            the robot does, with a warning that the primitive falls on its own (the paper
            records only primitives that stand alone) and every sequence through it will be
            predicted to fall.
          headers:
            Location:
              $ref: '#/components/headers/Location'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/RecordingSummary'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '409':
          $ref: '#/components/responses/IdempotencyInProgress'
        '422':
          $ref: '#/components/responses/UnprocessableEntity'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '507':
          $ref: '#/components/responses/InsufficientStorage'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
    get:
      tags: [recordings]
      summary: List a robot's recordings
      operationId: listRecordings
      security:
        - bearer: []
        - {}
      description: |
        Lists recording summaries, without the samples, in creation order. The filters
        combine with AND. `primitive` matches only `single` and `start_single` recordings;
        `from` and `to` match only interpolations. A name that does not exist matches
        nothing; it is not an error.
      parameters:
        - name: kind
          in: query
          required: false
          description: Only recordings of this kind.
          schema:
            $ref: '#/components/schemas/RecordingKind'
        - name: primitive
          in: query
          required: false
          description: Only `single`/`start_single` recordings of this primitive.
          schema:
            type: string
        - name: from
          in: query
          required: false
          description: Only interpolations starting from this primitive.
          schema:
            type: string
        - name: to
          in: query
          required: false
          description: Only interpolations leading into this primitive.
          schema:
            type: string
        - $ref: '#/components/parameters/Limit'
        - $ref: '#/components/parameters/Cursor'
      responses:
        '200':
          description: One page of recording summaries.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/RecordingPage'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /v1/robots/{robot}/recordings/{id}:
    parameters:
      - $ref: '#/components/parameters/Robot'
      - $ref: '#/components/parameters/RecordingId'
    get:
      tags: [recordings]
      summary: Get a recording with its samples
      operationId: getRecording
      security:
        - bearer: []
        - {}
      description: Gets one recording of the robot by its id, with its samples and, for a simulated recording, its seed.
      responses:
        '200':
          description: The recording, including `angle_x` and `angle_y`.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Recording'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
    delete:
      tags: [recordings]
      summary: Delete a recording
      operationId: deleteRecording
      security:
        - bearer: []
        - {}
      description: |
        Deletes one iteration. The other iterations of the key keep their numbers. The
        numbering continues from the highest iteration that remains.
      responses:
        '204':
          description: The recording is gone.
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '507':
          $ref: '#/components/responses/InsufficientStorage'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /v1/robots/{robot}/coverage:
    parameters:
      - $ref: '#/components/parameters/Robot'
    get:
      tags: [recordings]
      summary: Count recorded iterations per recording key
      operationId: getCoverage
      security:
        - bearer: []
        - {}
      description: |
        Counts the recorded iterations of every recording key. This covers `single` and
        `start_single` of every primitive and `interpolation` of every ordered pair of
        distinct primitives. `missing` lists every key without any recording; `complete` is
        true when none is missing. The answer is not paged, and `interpolations` grows as
        n·(n−1) for n primitives.
      responses:
        '200':
          description: The robot's recording coverage.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Coverage'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /v1/robots/{robot}/predictions:
    parameters:
      - $ref: '#/components/parameters/Robot'
    post:
      tags: [predictions]
      summary: Predict whether sequences of primitives make the robot fall
      operationId: predictFalls
      security:
        - bearer: []
        - {}
      description: |
        Predicts, for each sequence P1 … Pn, whether executing it makes the robot fall. The
        prediction stitches `single` of P1 together with, for each later Pi, the
        `interpolation` from P(i−1) to Pi and the `start_single` of Pi. Where a key has
        several iterations, the one closest to their median is used. Every needed recording
        must exist. What happens when some are missing depends on `missing`:
        * `fail` (the default): the answer is 422 `missing-recordings`, which lists all
          missing keys.
        * `simulate`: the service queues simulation jobs for the missing keys and answers
          202 with them (QueuedJobs) instead of predicting. Each missing key is filled up to
          `iterations` recordings (1 to 100, default 10), counting the iterations that
          queued or running jobs will record already, so `jobs` is empty when earlier jobs
          cover every missing key. Ask again once the jobs have succeeded. This needs a
          robot the simulator knows and keyframes on every primitive of the missing keys;
          otherwise the answer is 422 `invalid-input`. `iterations` is only used (and
          checked) when simulations are queued.

        **Which sequences.** Give exactly one of `sequences` and `generate`; giving both or
        neither is 422 `invalid-input`.
        * `sequences` is a list of 1 to 100000 sequences, each of 1 to 1000 primitive names.
          A primitive may not follow itself.
        * `generate` lists every sequence that expresses each of the given labels exactly
          once, with one primitive per label. Two neighbouring primitives may not share any
          label. With `order: any` (the default) the labels may come in every order; with
          `fixed` they come in the given order. For the paper's charades task (three labels,
          two primitives each, any order) that is 2×2×2×3! = 48 sequences. The order of the
          enumeration is deterministic. Enumerations of more than 100000 sequences are
          refused (422). So are more than 12 labels with `any` or 64 with `fixed`.

        **Results** come in request order (or enumeration order for `generate`), one per
        sequence, with the effective parameters echoed back.

        **Parameters** (`params`, all optional) default to the paper's values:
        `inertial_multiplier` 90, `fallen_threshold` 1.0, `acc_threshold` 0.005,
        `step_multiplier_dec` 0.001 and `axis` `y`. With `axis: both` a sequence falls if
        either axis falls, and `fall_axis` says which axis fell first (`x` on a tie).

        **Trajectories** are returned only with `include_trajectories: true`, and then for at
        most 1000 sequences. `predicted` (the predicted body angle) and `stitched` (the
        stitched recordings) have equal length. Both include the recorded `single_{P1}` part.
        With `axis: both`, `predicted`/`stitched` carry angle Y and `predicted_x`/`stitched_x`
        carry angle X. Otherwise they carry the chosen axis and the `_x` fields are absent.

        Unknown fields anywhere in the body are errors (422).
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/PredictionRequest'
            examples:
              sequences:
                summary: Explicit sequences
                value:
                  sequences: [[wave, bow, clap], [bow, wave]]
                  params: {axis: both}
                  include_trajectories: false
              generate:
                summary: Every sequence expressing three labels
                value:
                  generate: {labels: [happy, sad, angry], order: any}
              simulate:
                summary: Simulate whatever recordings are missing
                value:
                  sequences: [[wave, bow]]
                  missing: simulate
                  iterations: 5
      parameters:
        - $ref: '#/components/parameters/IdempotencyKey'
      responses:
        '200':
          description: One result per sequence, in request order, and the parameters used.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/PredictionResponse'
        '202':
          description: |
            Only with `missing: simulate`: recordings were missing, and these jobs were
            queued to simulate them. Nothing was predicted.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/QueuedJobs'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '409':
          $ref: '#/components/responses/IdempotencyInProgress'
        '422':
          $ref: '#/components/responses/UnprocessableEntity'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '507':
          $ref: '#/components/responses/InsufficientStorage'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /v1/robots/{robot}/searches:
    parameters:
      - $ref: '#/components/parameters/Robot'
    post:
      tags: [predictions]
      summary: Find the safest sequences that express a task's labels
      operationId: searchSafest
      security:
        - bearer: []
        - {}
      description: |
        Answers the `k` candidates of a task that do not fall, with the lowest peak |angle|,
        best first, without listing the candidates: a task of 8 labels over 25 primitives each
        has 25^8 ≈ 1.5 × 10^11. The candidates are those `generate` of a prediction would list
        for the same `labels` and `order` (one primitive per label, no two neighbours sharing a
        label), without the `exclude_primitives`. Each is predicted as a prediction request
        would predict it, with the same `params`.

        **Exact.** A prefix's peak never decreases when it is extended, and a prefix that
        falls makes all its extensions fall, so a best-first search over prefixes finds the
        exact answer. Ties of peak go by the robot's primitive order (creation order),
        position by position.

        **Budget.** The search predicts at most `max_prefixes` prefixes (default 1000000, at
        most 4000000; about 170 bytes of memory each until the answer). When the budget stops
        it first, `exhausted` is false and `results` holds the best complete candidates met
        so far, best first, possibly fewer than `k`. `explored` says how many prefixes were
        predicted.

        **Recordings.** Every recording some candidate needs must exist (the single of every
        possible first primitive, and the interpolation and start_single of every possible
        step); otherwise the answer is 422 `missing-recordings`, listing all of them.

        Labels no candidate can express, unknown primitive names, `k` outside 1–1000 and
        unknown fields are 422 `invalid-input`.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/SearchRequest'
            examples:
              fixed:
                summary: The ten safest ways to be angry, then sad, then surprised
                value:
                  labels: [angry, sad, surprised]
                  order: fixed
                  k: 10
                  exclude_primitives: [shrug]
      parameters:
        - $ref: '#/components/parameters/IdempotencyKey'
      responses:
        '200':
          description: The safest candidates, best first, and what the search took.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SearchResponse'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '409':
          $ref: '#/components/responses/IdempotencyInProgress'
        '422':
          $ref: '#/components/responses/UnprocessableEntity'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '507':
          $ref: '#/components/responses/InsufficientStorage'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /v1/robots/{robot}/repairs:
    parameters:
      - $ref: '#/components/parameters/Robot'
    post:
      tags: [predictions]
      summary: Other sequences of a sequence's task that are predicted to stand, safest first
      operationId: repairSequence
      security:
        - bearer: []
        - {}
      description: |
        Answers up to `k` other sequences that express the same task as `sequence` and are
        predicted to stand (Algorithm 1), lowest `p_fall` first, then lowest peak |angle|, then
        the robot's primitive order. The task is the sequence's labels, one primitive per
        label: each primitive's only label, or the one `labels` names per position. `fixed`
        keeps the labels' order; `any` (the default) may permute them, never with two
        primitives of one label side by side (as `generate` defines the candidates).

        **Exact.** The search of `/searches` ranks by the ensemble's `p_fall` (calibrated on
        the robot's trials when it has some, as a prediction's is): a standing prefix's
        probability never decreases when it is extended, so the best-first search over
        prefixes meets the answer in order without listing the candidates.

        **Budget.** At most `max_prefixes` prefixes (default 100000, at most 400000; each keeps
        every lane of the ensemble on every watched axis, 64 bytes a lane and axis: about
        0.7 KB with ten members on one axis). The search keeps at most 4,400,000 such states
        (about 280 MB): a budget beyond that for a large ensemble is lowered to it.
        `exhausted` says whether the search finished.

        **Nothing to offer** is a 200 with an empty `repairs` and a `reason`: no other
        candidate stands, or the candidates need recordings the robot lacks (`missing` lists
        them; the search does not run).

        Unknown primitives, labels a primitive does not carry, a sequence whose primitives
        carry several labels without `labels`, a label twice, `k` outside 1–100 and unknown
        fields are 422 `invalid-input`.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/RepairRequest'
            examples:
              any:
                summary: Three standing ways to express what a falling sequence expresses
                value:
                  sequence: [Surprised1, Sad2, Angry2]
                  order: any
                  k: 3
      parameters:
        - $ref: '#/components/parameters/IdempotencyKey'
      responses:
        '200':
          description: The repairs, best first, and why there are fewer than `k` when there are.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/RepairResponse'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '409':
          $ref: '#/components/responses/IdempotencyInProgress'
        '422':
          $ref: '#/components/responses/UnprocessableEntity'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '507':
          $ref: '#/components/responses/InsufficientStorage'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /v1/robots/{robot}/simulations:
    parameters:
      - $ref: '#/components/parameters/Robot'
    post:
      tags: [simulations]
      summary: Queue simulations of recordings or of whole sequences
      operationId: queueSimulations
      security:
        - bearer: []
        - {}
      description: |
        Queues simulation jobs and answers 202 with them at once, with their overall
        `progress` and `jobs_url`, the list of exactly these jobs, whose `progress` follows
        them as they run (a fill's overall progress); the simulations run in the
        background (see Simulation in the introduction). Follow a job with
        `GET /v1/jobs/{id}`. The robot must be of a model the simulator knows (`nao-h25` or
        `nao-h21`); an `other` robot gets 422. A request is one of two forms:

        * `{"fill": "missing"}` tops up every recording key of the robot to `iterations`
          recordings (default 10): `single` and `start_single` of every primitive and
          `interpolation` of every ordered pair of distinct primitives. It counts the
          recordings already stored plus the iterations that queued or running jobs of the
          robot will still record, and queues one job per key that falls short, for the
          difference. Keys involving a primitive without keyframes are skipped: it cannot
          be simulated. When nothing is missing the answer is 200 with no jobs and a
          `detail` that says so ("nothing to fill: ..."). A fill names no primitives.
        * `{"kind": ...}` queues one job of that kind: `single` or `start_single` names
          `primitive`; `interpolation` names `from` and `to` (two different primitives);
          `sequence` names `sequence`, 1 to 1000 primitives where none directly follows
          itself. Every named primitive must exist and have keyframes (otherwise 422, not
          404). Exactly the fields of the kind may be given. `iterations` defaults to 10,
          or 1 for `sequence`.

        Giving both `fill` and `kind`, or neither, is 422. `iterations` must be 1 to 100.

        Each job runs its iterations one after the other. Iteration i (from 0) is simulated
        with a seed derived from the job's `seed` and i. For a `kind` request the job's seed
        is the request's `seed`; for a fill, each job's seed is derived from the request's
        `seed` and the job's position in the answer. Without `seed` the server picks one.
        The same seed therefore gives the same recordings. `single`, `start_single` and
        `interpolation` jobs store each iteration as the next recording of their key, with
        `source: simulated` and the iteration's seed. `sequence` jobs store one trial per
        iteration (with the job's id, the iteration's seed and the body angles) and no
        recordings.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/SimulationRequest'
            examples:
              fill:
                summary: Simulate every missing recording, 10 iterations each
                value:
                  fill: missing
              single:
                summary: Five iterations of one primitive, reproducibly
                value:
                  kind: single
                  primitive: wave
                  iterations: 5
                  seed: 42
              sequence:
                summary: Three trials of a whole sequence
                value:
                  kind: sequence
                  sequence: [wave, bow, clap]
                  iterations: 3
      parameters:
        - $ref: '#/components/parameters/IdempotencyKey'
      responses:
        '200':
          description: |
            A fill found nothing missing: nothing was queued, `jobs` is empty and `detail`
            says why.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/QueuedJobs'
        '202':
          description: The jobs were queued, in queue order.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/QueuedJobs'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '409':
          $ref: '#/components/responses/IdempotencyInProgress'
        '422':
          $ref: '#/components/responses/UnprocessableEntity'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '507':
          $ref: '#/components/responses/InsufficientStorage'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /v1/robots/{robot}/jobs:
    parameters:
      - $ref: '#/components/parameters/Robot'
    get:
      tags: [jobs]
      summary: List a robot's simulation jobs
      operationId: listJobs
      security:
        - bearer: []
        - {}
      description: |
        Lists the robot's jobs, in creation order (the order they run in), with the overall
        `progress` of every job the filters match (not only this page's). The filters
        combine with AND: `status`, and the id range `first_job`..`last_job` (inclusive),
        which a simulation request's `jobs_url` gives, so that a fill's overall progress is
        one GET. An unknown `status` is 400.
      parameters:
        - name: status
          in: query
          required: false
          description: Only jobs in this status.
          schema:
            $ref: '#/components/schemas/JobStatus'
        - name: first_job
          in: query
          required: false
          description: Only jobs with this id or a later one.
          schema:
            type: integer
            format: int64
        - name: last_job
          in: query
          required: false
          description: Only jobs with this id or an earlier one.
          schema:
            type: integer
            format: int64
        - $ref: '#/components/parameters/Limit'
        - $ref: '#/components/parameters/Cursor'
      responses:
        '200':
          description: One page of jobs, in creation order, and the progress of all that match.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/JobPage'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /v1/robots/{robot}/jobs/events:
    parameters:
      - $ref: '#/components/parameters/Robot'
    get:
      tags: [jobs]
      summary: Follow a robot's jobs as server-sent events
      operationId: streamJobEvents
      security:
        - bearer: []
        - {}
      description: |
        A `text/event-stream` (for a browser's `EventSource`, or any SSE client) of the
        robot's simulation jobs. It starts with every job that is queued or running, then
        sends a job each time one is queued, changes status, stores an iteration or fails a
        store attempt, and once more when it ends. Each event is `event: job`, `id:` the
        job's id, and `data:` the Job as JSON. Changes are looked for every 0.5 s, so a job
        that changes several times in between is sent once, as it is then. Comments keep the
        connection alive every 15 s. The stream ends after 15 minutes (EventSource
        reconnects by itself), when the robot is deleted, or after `event: error` when the
        jobs cannot be read.
      responses:
        '200':
          description: The event stream.
          content:
            text/event-stream:
              schema:
                type: string
              example: |
                event: job
                id: 12
                data: {"id":12,"robot":"nao","kind":"single","primitives":["Wave"],"iterations":3,"completed":1,"progress":0.3333333333333333,"status":"running","error":null,"attempts":0,"seed":42,"created_at":"2026-12-21T21:00:00.000Z","started_at":"2026-12-21T21:00:00.100Z","finished_at":null}

        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /v1/jobs/{id}:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [jobs]
      summary: Get a simulation job and its progress
      operationId: getJob
      security:
        - bearer: []
        - {}
      description: |
        Gets a job by its id (job ids are unique across robots). `completed` and
        `progress` grow as iterations are stored; `status` says whether it is queued,
        running or has ended.

        With `wait`, the answer comes as soon as the job changes (its status, `completed`,
        or a failed store attempt), or once `wait` seconds have passed with the job as it
        is then, or at once for a job that has ended: a long-poll, so a client follows a
        job by asking again with `wait` until its status is final, without polling. The
        wait is cut to a second below the server's request timeout.
      parameters:
        - name: wait
          in: query
          required: false
          description: Seconds to wait for the job to change, 0 to 60.
          schema:
            type: number
            minimum: 0
            maximum: 60
      responses:
        '200':
          description: The job.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Job'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
    delete:
      tags: [jobs]
      summary: Cancel a simulation job
      operationId: cancelJob
      security:
        - bearer: []
        - {}
      description: |
        Cancels a queued or running job; the job is kept, with status `cancelled`. A
        running job stops at its next check. The iteration it is simulating is not stored;
        the iterations it completed before are kept. Cancelling a cancelled job changes
        nothing and answers 200 as well. A job that has succeeded or failed cannot be
        cancelled (409).
      responses:
        '200':
          description: The job as it is now, with status `cancelled`.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Job'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          $ref: '#/components/responses/JobEnded'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '507':
          $ref: '#/components/responses/InsufficientStorage'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /v1/robots/{robot}/trials:
    parameters:
      - $ref: '#/components/parameters/Robot'
    post:
      tags: [trials]
      summary: Record the outcome of a sequence executed on the robot
      operationId: createTrial
      security:
        - bearer: []
        - {}
      description: |
        Stores a trial: a sequence executed as a whole, whether the robot fell and, if it
        did, when. Trials of the real robot are uploaded here (`source: uploaded`);
        `sequence` simulation jobs store theirs themselves (`source: simulated`).

        `sequence` must name 1 or more existing primitives of the robot (otherwise 422, not
        404). `fall_time_s` may only be given when `fell` is true, and must be at least 0.
        The body angles are optional: give both `angle_x` and `angle_y` or neither. They
        must have equal lengths of 1 to 1000000 finite samples, in radians, and are stored
        at the robot's `sample_rate_hz`. The answer is the trial without its angles.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/NewTrial'
      parameters:
        - $ref: '#/components/parameters/IdempotencyKey'
      responses:
        '201':
          description: The trial was stored.
          headers:
            Location:
              $ref: '#/components/headers/Location'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Trial'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '409':
          $ref: '#/components/responses/IdempotencyInProgress'
        '422':
          $ref: '#/components/responses/UnprocessableEntity'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '507':
          $ref: '#/components/responses/InsufficientStorage'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
    get:
      tags: [trials]
      summary: List a robot's trials
      operationId: listTrials
      security:
        - bearer: []
        - {}
      description: Lists the robot's trials, uploaded and simulated, without their body angles, in creation order.
      parameters:
        - $ref: '#/components/parameters/Limit'
        - $ref: '#/components/parameters/Cursor'
      responses:
        '200':
          description: One page of trials, in creation order.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/TrialPage'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /v1/robots/{robot}/trials/{id}:
    parameters:
      - $ref: '#/components/parameters/Robot'
      - $ref: '#/components/parameters/TrialId'
    get:
      tags: [trials]
      summary: Get a trial with its body angles
      operationId: getTrial
      security:
        - bearer: []
        - {}
      description: Gets one trial, with `angle_x` and `angle_y` (null when the trial has no body angles). `<id>.mcap` gives the angles as a ROS 2 bag.
      responses:
        '200':
          description: The trial, including `angle_x` and `angle_y`.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/TrialWithAngles'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /v1/robots/{robot}/trials/{id}.mcap:
    parameters:
      - $ref: '#/components/parameters/Robot'
      - $ref: '#/components/parameters/TrialId'
    get:
      tags: [trials]
      summary: Export a trial's body angles as a ROS 2 bag
      operationId: exportTrialBag
      security:
        - bearer: []
        - {}
      description: |
        Writes the trial's body angles as an MCAP bag (zstd chunks, profile `ros2`) with one
        `sensor_msgs/msg/Imu` topic, `/imu/torso`, for Foxglove or `ros2 bag play`. Message k
        is stamped (and logged) at k / `sample_rate_hz` s from 0; its orientation is the roll
        AngleX and pitch AngleY with no yaw (tf2's `setRPY`), in frame `torso`; angular
        velocity and linear acceleration are marked not given (covariance −1, REP 145).
        Uploading the bag as a recording gives the angles back. A trial without body angles
        gets 409.
      responses:
        '200':
          description: The bag.
          headers:
            Content-Disposition:
              description: '`attachment; filename="<robot>-trial-<id>.mcap"`'
              schema:
                type: string
          content:
            application/x-mcap:
              schema:
                type: string
                format: binary
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          $ref: '#/components/responses/Conflict'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /v1/robots/{robot}/evaluations:
    parameters:
      - $ref: '#/components/parameters/Robot'
    post:
      tags: [evaluations]
      summary: Evaluate the predictions against the robot's trials
      operationId: createEvaluation
      security:
        - bearer: []
        - {}
      description: |
        Runs ProFeaSM over the sequences of the robot's trials once for each of
        `inertial_multipliers` and scores the predictions against what happened (the
        paper's Fig. 3). The evaluation is stored, and the answer is 201 with its Location.

        **Truth.** Only trials of `source` count (`simulated`, `uploaded` or `any`, the
        default). Trials are grouped by distinct sequence. A sequence counts as falling when
        more than half of its trials fell (the majority); `sequences` lists each with its
        number of trials (`runs`) and of trials that fell (`runs_fell`). A robot without any
        trial of that source gives 422 `invalid-input` at `/source`.

        **Scores.** A fall is the positive class. For each multiplier, `points` gives the
        confusion counts (`tp`, `fp`, `fn`, `tn`, one per distinct sequence), the precision
        TP / (TP + FP), null when no sequence is predicted to fall, and the recall
        TP / (TP + FN), null when no sequence fell.

        **Recommendation.** `recommended_inertial_multiplier` is the multiplier with the
        highest precision among the points whose recall is at least `target_recall`
        (default 1), the smaller multiplier on a tie (a null precision counts as 0). It is
        null when no point reaches the target recall.

        **Baseline.** `stitch_only` scores ProFeaSM with the multiplier at 0: the step
        multiplier then stays 1, so the prediction is the stitched trajectory itself,
        checked against `fallen_threshold`. It shows what ProFeaSM adds.

        **Input.** `inertial_multipliers` holds 1 to 100 numbers from 0 to 1000 (default
        10, 20, …, 100, the paper's sweep). `params` takes the other prediction parameters
        with the paper's defaults; giving `params.inertial_multiplier` is 422
        `invalid-input` (the sweep goes in `inertial_multipliers`). `target_recall` must be
        above 0 and at most 1. All these violations are reported together. Every recording
        the trials' sequences need must exist, or the answer is 422 `missing-recordings`
        listing all missing keys (nothing is simulated). Unknown fields are errors (422).
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/EvaluationRequest'
            examples:
              defaults:
                summary: The paper's sweep against all trials
                value: {}
              simulated:
                summary: Chosen multipliers against simulated trials only
                value:
                  inertial_multipliers: [60, 80, 90, 100]
                  params: {axis: both}
                  source: simulated
                  target_recall: 0.9
      parameters:
        - $ref: '#/components/parameters/IdempotencyKey'
      responses:
        '201':
          description: The evaluation was run and stored.
          headers:
            Location:
              $ref: '#/components/headers/Location'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Evaluation'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '409':
          $ref: '#/components/responses/IdempotencyInProgress'
        '422':
          $ref: '#/components/responses/UnprocessableEntity'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '507':
          $ref: '#/components/responses/InsufficientStorage'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
    get:
      tags: [evaluations]
      summary: List a robot's evaluations
      operationId: listEvaluations
      security:
        - bearer: []
        - {}
      description: Lists the robot's stored evaluations, each in full, in creation order.
      parameters:
        - $ref: '#/components/parameters/Limit'
        - $ref: '#/components/parameters/Cursor'
      responses:
        '200':
          description: One page of evaluations, in creation order.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/EvaluationPage'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /v1/robots/{robot}/evaluations/{id}:
    parameters:
      - $ref: '#/components/parameters/Robot'
      - $ref: '#/components/parameters/EvaluationId'
    get:
      tags: [evaluations]
      summary: Get an evaluation
      operationId: getEvaluation
      security:
        - bearer: []
        - {}
      description: Gets one stored evaluation of the robot, as it was answered when it was created.
      responses:
        '200':
          description: The evaluation.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Evaluation'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /v1/robots/{robot}/evaluations/{id}/plot.svg:
    parameters:
      - $ref: '#/components/parameters/Robot'
      - $ref: '#/components/parameters/EvaluationId'
    get:
      tags: [evaluations]
      summary: Plot an evaluation's precision-recall curve
      operationId: plotEvaluation
      security:
        - bearer: []
        - {}
      description: |
        The paper's Fig. 3 for this evaluation as SVG: precision against recall, one point
        per inertial multiplier, each labelled with its multiplier. Points whose precision or
        recall is undefined (nothing predicted to fall, or nothing fell) are left out. With
        the `ETag` of a figure it holds in `If-None-Match`, a client gets 304.
      parameters:
        - $ref: '#/components/parameters/IfNoneMatch'
      responses:
        '200':
          description: The figure.
          headers:
            ETag:
              $ref: '#/components/headers/ETag'
          content:
            image/svg+xml:
              schema:
                type: string
        '304':
          $ref: '#/components/responses/NotModified'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /v1/robots/{robot}/predictions/plot.svg:
    parameters:
      - $ref: '#/components/parameters/Robot'
    get:
      tags: [predictions]
      summary: Plot a sequence's body angle Y
      operationId: plotPrediction
      security:
        - bearer: []
        - {}
      description: |
        The paper's Fig. 2 for one sequence as SVG: the body angle Y measured when the
        sequence was executed (the robot's latest trial of it that kept body angles, when
        there is one), the stitched trajectory (Algorithm 4) and ProFeaSM's prediction, the
        ±fallen_threshold lines (1.0 rad) and where each primitive and interpolation starts.
        The other parameters are the paper's defaults. With the `ETag` of a figure it holds
        in `If-None-Match`, a client gets 304 while the robot's data give the same figure.
      parameters:
        - $ref: '#/components/parameters/IfNoneMatch'
        - name: sequence
          in: query
          required: true
          description: The sequence, primitive names separated by commas, e.g. `Sad2,Angry2,Surprised1`.
          schema:
            type: string
        - name: inertial_multiplier
          in: query
          required: false
          description: The multiplier to predict with (0 to 1000; default 90).
          schema:
            type: number
            minimum: 0
            maximum: 1000
            default: 90
      responses:
        '200':
          description: The figure.
          headers:
            ETag:
              $ref: '#/components/headers/ETag'
          content:
            image/svg+xml:
              schema:
                type: string
        '304':
          $ref: '#/components/responses/NotModified'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '422':
          $ref: '#/components/responses/UnprocessableEntity'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /v1/robots/{robot}/experiments:
    parameters:
      - $ref: '#/components/parameters/Robot'
    post:
      tags: [experiments]
      summary: Run the charades experiment on the robot's library
      operationId: createExperiment
      security:
        - bearer: []
        - {}
      description: |
        Runs the paper's charades protocol (Section 4) on the robot's own primitives, with
        its model, initial pose, velocity fraction and interpolation as registered, in the
        background. The answer is 202 with the experiment (status `queued`) and its
        Location; follow it with `GET` until its status is final.

        **Protocol.** The sequences are those of `labels`: one primitive per label, the
        labels in any order (only primitives with keyframes take part). The stages, which
        `stage` and `progress` show as they run:
        1. `singles`: each primitive alone, `runs` seeded runs simulated directly (a check
           of the library's premise that no primitive falls alone; not stored);
        2. `recordings`: every recording key the sequences need is topped up to
           `iterations` iterations by simulation jobs (keys that have them already get
           none), progress in stored iterations;
        3. `trials`: every sequence executed `runs` times by one `sequence` job each,
           storing the trials that are the truth;
        4. `fidelity` (only with `fidelity_check`): the trials run again at the 1 kHz
           reference, each sequence's first runs until its majority there is decided;
        5. `evaluation`: an evaluation over inertial multipliers 10, 20, …, 300 against this
           experiment's own trials only, with a held-out calibration (4 folds, fewer for
           fewer sequences), stored like `POST …/evaluations` stores one.

        The jobs are ordinary jobs of the robot (`GET …/jobs`), run by the worker pool of
        any process on the database; the runs' seeds derive from `seed`, so the same
        request on the same library and build gives the same report.

        **Rules.** A robot has at most one experiment that has not ended (409 otherwise).
        The robot must be of a model the simulator knows and have labelled primitives with
        keyframes; every label must be carried by one of them, none given twice, and the
        labels may generate at most `max_sequences` sequences. Violations are 422
        `invalid-input` with pointers (`/labels/1`, `/runs`, `/max_sequences`), all the
        field ranges reported together.

        **Ending.** A job that fails or is cancelled fails the experiment (its `error` says
        which); a failed or cancelled experiment cancels its jobs that have not ended.
        Experiments are not resumed: one whose process shut down or crashed is failed (at
        shutdown at once, after a crash once its lease of `--lease-seconds` expires), and a
        new POST runs the protocol again (recordings already made count). Deleting the robot
        deletes its experiments.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/ExperimentRequest'
            examples:
              defaults:
                summary: Every label of the library, m = 10, 10 runs, no fidelity check
                value: {}
              small:
                summary: Three labels, m = 1, two runs per sequence, a fixed seed
                value:
                  labels: [angry, sad, surprised]
                  iterations: 1
                  runs: 2
                  seed: 7
      parameters:
        - $ref: '#/components/parameters/IdempotencyKey'
      responses:
        '202':
          description: The experiment is stored and starts in the background.
          headers:
            Location:
              $ref: '#/components/headers/Location'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Experiment'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          $ref: '#/components/responses/ExperimentUnfinished'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/UnprocessableEntity'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '507':
          $ref: '#/components/responses/InsufficientStorage'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
    get:
      tags: [experiments]
      summary: List a robot's experiments
      operationId: listExperiments
      security:
        - bearer: []
        - {}
      description: Lists the robot's experiments of every status, each in full, in creation order.
      parameters:
        - $ref: '#/components/parameters/Limit'
        - $ref: '#/components/parameters/Cursor'
      responses:
        '200':
          description: One page of experiments, in creation order.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ExperimentPage'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /v1/robots/{robot}/experiments/{id}:
    parameters:
      - $ref: '#/components/parameters/Robot'
      - $ref: '#/components/parameters/ExperimentId'
    get:
      tags: [experiments]
      summary: Get an experiment, its progress and its report
      operationId: getExperiment
      security:
        - bearer: []
        - {}
      description: |
        Gets one experiment of the robot: its `status`, the `stage` it is at (or ended at)
        with that stage's `progress`, updated as its jobs store iterations, and once it has
        succeeded its `report`. `error` says why a failed one failed.
      responses:
        '200':
          description: The experiment.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Experiment'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
    delete:
      tags: [experiments]
      summary: Cancel an experiment
      operationId: cancelExperiment
      security:
        - bearer: []
        - {}
      description: |
        Cancels a queued or running experiment and the jobs it queued that have not ended
        (what they stored is kept); the experiment is kept, with status `cancelled`, and its
        orchestration stops within seconds. Cancelling a cancelled experiment changes
        nothing and answers 200 as well. One that has succeeded or failed cannot be
        cancelled (409).
      responses:
        '200':
          description: The experiment as it is now, with status `cancelled`.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Experiment'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          $ref: '#/components/responses/ExperimentEnded'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/RequestHeaderFieldsTooLarge'
        '507':
          $ref: '#/components/responses/InsufficientStorage'
        '500':
          $ref: '#/components/responses/InternalServerError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
components:
  securitySchemes:
    bearer:
      type: http
      scheme: bearer
      description: |
        The token configured with PROFEASM_TOKEN. It is only required when that variable
        is set.
  headers:
    ETag:
      description: A weak validator of the body (`W/"<hex>"`), for `If-None-Match`.
      schema:
        type: string
        examples: ['W/"9f2c1e0b7a6d5c4b3a29180716f5e4d3"']
    Location:
      description: The path of the created resource.
      schema:
        type: string
        examples: [/v1/robots/nao-1]
    WWW-Authenticate:
      description: Always `Bearer`.
      schema:
        type: string
        const: Bearer
  parameters:
    IfNoneMatch:
      name: If-None-Match
      in: header
      required: false
      description: ETags the client holds (or `*`); when one is the current body's, the answer is 304 without a body.
      schema:
        type: string
    IdempotencyKey:
      name: Idempotency-Key
      in: header
      required: false
      description: |
        Makes a retry of this POST safe. The first answer (status, `Content-Type`,
        `Location` and body) is stored for 24 hours (`--idempotency-hours`) and replayed,
        with the header `Idempotency-Replayed: true`, for a request with the same key and the
        same method, path, query, content type and body; nothing runs again. The same key with
        a different request is 422 `urn:profeasm:problem:idempotency-key-reused`; while the
        first request with the key is still being handled, another one is 409 (retry later).
        A 5xx answer is not stored, so a retry runs again. Keys are global (not scoped per
        token): use unique ones, such as UUIDs. A key must be 1–255 visible ASCII characters,
        else 400. Without the header a POST runs every time it is sent.
      schema:
        type: string
        minLength: 1
        maxLength: 255
        pattern: '^[!-~]+$'
    Robot:
      name: robot
      in: path
      required: true
      description: The robot's name.
      schema:
        $ref: '#/components/schemas/Name'
    Primitive:
      name: primitive
      in: path
      required: true
      description: The primitive's name, unique within its robot.
      schema:
        $ref: '#/components/schemas/Name'
    RecordingId:
      name: id
      in: path
      required: true
      description: The recording's id. A value that is not an integer gives 400.
      schema:
        type: integer
        format: int64
    JobId:
      name: id
      in: path
      required: true
      description: The job's id, unique across robots. A value that is not an integer gives 400.
      schema:
        type: integer
        format: int64
    TrialId:
      name: id
      in: path
      required: true
      description: The trial's id. A value that is not an integer gives 400.
      schema:
        type: integer
        format: int64
    EvaluationId:
      name: id
      in: path
      required: true
      description: The evaluation's id. A value that is not an integer gives 400.
      schema:
        type: integer
        format: int64
    ExperimentId:
      name: id
      in: path
      required: true
      description: The experiment's id. A value that is not an integer gives 400.
      schema:
        type: integer
        format: int64
    Limit:
      name: limit
      in: query
      required: false
      description: The page size. A value outside 1–1000 gives 400.
      schema:
        type: integer
        minimum: 1
        maximum: 1000
        default: 100
    Cursor:
      name: cursor
      in: query
      required: false
      description: |
        The `next_cursor` of the previous page. It is opaque, and a cursor this server did
        not issue gives 400.
      schema:
        type: string
  responses:
    WebPage:
      description: The page.
      content:
        text/html:
          schema: {type: string}
    ToLogin:
      description: A token is configured and the browser has no session; on to `/login?next=…`.
      headers:
        Location:
          schema: {type: string}
    WebBadRequest:
      description: A malformed query, shown as a page (or, when the query cannot be read at all, as a problem).
      content:
        text/html:
          schema: {type: string}
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    WebNotFound:
      description: No such robot, shown as a page.
      content:
        text/html:
          schema: {type: string}
    WebRefused:
      description: What the prediction or search refused (unknown names, missing recordings, values out of range), shown on the page.
      content:
        text/html:
          schema: {type: string}
    WebServerError:
      description: The server failed; the page says so and the cause is in its log.
      content:
        text/html:
          schema: {type: string}
    IdempotencyInProgress:
      description: |
        A request with the same `Idempotency-Key` is still being handled; retry once it has
        answered (the retry then gets its answer replayed).
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
          example:
            type: urn:profeasm:problem:conflict
            title: Conflict
            status: 409
            detail: a request with this Idempotency-Key is still being handled; retry
    BadRequest:
      description: |
        The request is malformed. Examples are malformed JSON, an invalid query
        (`limit` out of range, a foreign cursor, an unknown query parameter), or a path
        parameter that does not parse.
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
          example:
            type: urn:profeasm:problem:bad-request
            title: Bad Request
            status: 400
            detail: limit must be between 1 and 1000, not 5000
    Unauthorized:
      description: A token is configured and the request did not present it as a bearer token.
      headers:
        WWW-Authenticate:
          $ref: '#/components/headers/WWW-Authenticate'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
          example:
            type: urn:profeasm:problem:unauthorized
            title: Unauthorized
            status: 401
            detail: a valid bearer token is required
    NotFound:
      description: The robot, primitive, recording, job, trial, evaluation or experiment named in the path does not exist.
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
          example:
            type: urn:profeasm:problem:not-found
            title: Not Found
            status: 404
            detail: there is no robot named "nao-7"
    Conflict:
      description: |
        The name is taken already (by a robot, or by a primitive of the same robot), or, on a
        POST, a request with the same `Idempotency-Key` is still being handled (retry later).
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
          example:
            type: urn:profeasm:problem:conflict
            title: Conflict
            status: 409
            detail: a robot named "nao-1" exists already
    JobEnded:
      description: The job has succeeded or failed already, so it cannot be cancelled.
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
          example:
            type: urn:profeasm:problem:conflict
            title: Conflict
            status: 409
            detail: job 12 has succeeded already
    ExperimentUnfinished:
      description: |
        The robot has an experiment that has not ended (wait for it or cancel it), or a
        request with the same `Idempotency-Key` is still being handled (retry later).
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
          example:
            type: urn:profeasm:problem:conflict
            title: Conflict
            status: 409
            detail: robot nao-1 has an experiment that has not ended; wait for it or cancel it
    ExperimentEnded:
      description: The experiment has succeeded or failed already, so it cannot be cancelled.
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
          example:
            type: urn:profeasm:problem:conflict
            title: Conflict
            status: 409
            detail: experiment 3 has succeeded already
    PayloadTooLarge:
      description: The body is larger than the server accepts (16 MiB by default, see PROFEASM_MAX_BODY_BYTES); the detail states the limit in bytes.
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
          example:
            type: urn:profeasm:problem:payload-too-large
            title: Payload Too Large
            status: 413
            detail: the request body is larger than the 16777216 bytes this server accepts, counted decompressed (--max-body-bytes, PROFEASM_MAX_BODY_BYTES)
    UnsupportedMediaType:
      description: |
        The body's Content-Type is not accepted. JSON endpoints need `application/json`;
        recording uploads need `application/json`, `text/csv` or `application/x-mcap`; primitives take
        `application/json` or one of the keyframe file types.
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
          example:
            type: urn:profeasm:problem:unsupported-media-type
            title: Unsupported Media Type
            status: 415
            detail: send one of application/json, text/csv, application/x-mcap, not text/plain
    UnprocessableEntity:
      description: |
        The input breaks the rules. This comes in these forms:
        * `urn:profeasm:problem:invalid-input` with `errors` that list each offending field;
        * `urn:profeasm:problem:missing-recordings` (predictions and evaluations only) with
          `missing` that lists the recording keys a prediction needs but the robot lacks;
        * `urn:profeasm:problem:several-motions` (file imports only) with `candidates` that
          describe every motion of a file that holds several, or every IMU topic of a bag;
        * `urn:profeasm:problem:unprocessable-entity`, when the JSON body does not
          deserialize (an unknown or missing field, a wrong type, an invalid name or enum
          value). It has no extension member.
        * `urn:profeasm:problem:idempotency-key-reused` (POST only), when the request's
          `Idempotency-Key` was used for a different request (method, path, query, content
          type or body).
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
          examples:
            invalid-input:
              value:
                type: urn:profeasm:problem:invalid-input
                title: Unprocessable Entity
                status: 422
                detail: '/sample_rate_hz: must be above 0 and at most 10000 Hz'
                errors:
                  - pointer: /sample_rate_hz
                    detail: must be above 0 and at most 10000 Hz
            missing-recordings:
              value:
                type: urn:profeasm:problem:missing-recordings
                title: Unprocessable Entity
                status: 422
                detail: 2 recordings are missing
                missing:
                  - {kind: single, primitive: wave}
                  - {kind: interpolation, from: wave, to: bow}
            several-motions:
              value:
                type: urn:profeasm:problem:several-motions
                title: Unprocessable Entity
                status: 422
                detail: 2 exports hold motion; choose one with ?part= (see candidates)
                candidates:
                  - {index: 1, function: happy, line: 6, joints: [HeadPitch], duration_s: 1.5}
                  - {index: 2, function: surprised, line: 14, joints: [HeadYaw], duration_s: 2.0}
    NotModified:
      description: The client's copy (the `If-None-Match` ETag) is current; no body.
      headers:
        ETag:
          $ref: '#/components/headers/ETag'
    UriTooLong:
      description: |
        The request's path and query are longer than 8 KiB. (Past the HTTP parser's own
        limit, 64 KiB, the connection is answered 414 without a body.)
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
          example:
            type: urn:profeasm:problem:uri-too-long
            title: URI Too Long
            status: 414
            detail: the path and query are 9000 bytes, more than the 8192 this server reads
    RequestHeaderFieldsTooLarge:
      description: |
        The request has more than 64 header fields or more than 32 KiB of them. (Past the
        HTTP parser's own limits, 24,576 fields or a head of 1 MiB, the connection is
        answered 431 without a body.)
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
          example:
            type: urn:profeasm:problem:request-header-fields-too-large
            title: Request Header Fields Too Large
            status: 431
            detail: the request has 70 header fields of 1820 bytes; this server reads at most 64 fields of 32768 bytes
    InsufficientStorage:
      description: |
        The disk under the database is full. Nothing of the request was stored, reads still
        work, and the same request succeeds once space is freed.
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
          example:
            type: urn:profeasm:problem:insufficient-storage
            title: Insufficient Storage
            status: 507
            detail: the server's disk is full, so nothing was stored; reads still work. Free space on the database's volume (or delete recordings, trials or robots), then retry
    ServiceUnavailable:
      description: |
        The request took longer than the server allows (`--request-timeout-seconds`, 60 by
        default), or the database was unavailable (it could not be reached, a lock or a
        statement timed out). Nothing is half-written: an open transaction rolls back, but a
        write that had committed stays, so retry a POST with an `Idempotency-Key`, after the
        seconds that `Retry-After` gives.
      headers:
        Retry-After:
          description: Seconds to wait before retrying.
          schema: {type: integer, minimum: 1}
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
          example:
            type: urn:profeasm:problem:service-unavailable
            title: Service Unavailable
            status: 503
            detail: the request took longer than the 60 s this server allows (--request-timeout-seconds); retry it, or split the work
    InternalServerError:
      description: The server failed. The cause is in its log, not in the answer.
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
          example:
            type: urn:profeasm:problem:internal-server-error
            title: Internal Server Error
            status: 500
            detail: the server failed to answer; the cause is in its log
  schemas:
    Name:
      type: string
      pattern: '^[A-Za-z0-9_-]{1,64}$'
      description: A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
      examples: [nao-1]
    Model:
      type: string
      enum: [nao-h25, nao-h21, other]
      description: |
        The robot model. `nao-h25` and `nao-h21` have joint tables that keyframes are checked
        against, and the simulator can simulate them. `other` has neither.
    RecordingKind:
      type: string
      enum: [single, start_single, interpolation]
      description: |
        `single`: a primitive executed from the initial pose. `start_single`: a primitive
        executed from its own first keyframe. `interpolation`: the motion from the last
        keyframe of one primitive to the first keyframe of another.
    Source:
      type: string
      enum: [uploaded, simulated]
      description: |
        Where a recording's or a trial's samples came from: `uploaded` by a client, or
        `simulated` by a simulation job of the service.
    Timestamp:
      type: string
      format: date-time
      description: UTC with millisecond precision, such as 2024-05-01T12:34:56.789Z.
    Readiness:
      type: object
      additionalProperties: false
      required: [ready, database_writable, migrations_current, workers_alive, workers_started]
      properties:
        ready:
          type: boolean
          description: Every check below passed.
        database_writable:
          type: boolean
        migrations_current:
          type: boolean
        workers_alive:
          type: integer
          minimum: 0
        workers_started:
          type: integer
          minimum: 0
    Health:
      type: object
      additionalProperties: false
      required: [status]
      properties:
        status:
          type: string
          const: ok
    InterpolationProfile:
      type: string
      enum: [linear, minimum_jerk]
      description: |
        How the simulator moves joint targets between two keyframes. `linear`: at constant
        speed. `minimum_jerk`: the smooth minimum-jerk profile, with zero velocity and
        acceleration at both keyframes (its least move time is 15/8 of the linear one).
    NewRobot:
      type: object
      additionalProperties: false
      description: The server treats null in `velocity_fraction` and `interpolation` like an absent field.
      required: [name, model, sample_rate_hz]
      properties:
        name:
          $ref: '#/components/schemas/Name'
        model:
          $ref: '#/components/schemas/Model'
        sample_rate_hz:
          type: number
          minimum: 1
          maximum: 10000
          description: The sample rate of the robot's body-angle recordings, 1 to 10000 Hz. NAO's inertial unit runs at 100 Hz.
        initial_pose:
          type: [object, 'null']
          description: |
            Joint name → angle in radians: the pose every simulated execution starts from.
            Joints it does not name take their StandInit angle. Omit (or give null) for
            StandInit. Checked against the model's joint table like a keyframe's joints.
          propertyNames:
            pattern: '^[A-Za-z0-9_-]{1,64}$'
          additionalProperties:
            type: number
          examples:
            - {HeadPitch: 0.1, LShoulderPitch: 1.4, RShoulderPitch: 1.4}
        velocity_fraction:
          type: number
          exclusiveMinimum: 0
          maximum: 1
          default: 0.7
          description: The share of each joint's maximum velocity a simulated move may use.
        interpolation:
          $ref: '#/components/schemas/InterpolationProfile'
          default: linear
    Robot:
      type: object
      additionalProperties: false
      required: [name, model, sample_rate_hz, initial_pose, velocity_fraction, interpolation, created_at]
      properties:
        name:
          $ref: '#/components/schemas/Name'
        model:
          $ref: '#/components/schemas/Model'
        sample_rate_hz:
          type: number
          exclusiveMinimum: 0
          maximum: 10000
        initial_pose:
          type: [object, 'null']
          description: Joint name → angle in radians. Null means StandInit.
          additionalProperties:
            type: number
        velocity_fraction:
          type: number
          exclusiveMinimum: 0
          maximum: 1
          description: The share of each joint's maximum velocity a simulated move may use.
        interpolation:
          $ref: '#/components/schemas/InterpolationProfile'
        created_at:
          $ref: '#/components/schemas/Timestamp'
    RobotPage:
      type: object
      additionalProperties: false
      required: [items, next_cursor]
      properties:
        items:
          type: array
          items:
            $ref: '#/components/schemas/Robot'
        next_cursor:
          type: [string, 'null']
          description: Pass this as `cursor` to get the next page; null on the last page.
    Keyframe:
      type: object
      additionalProperties: false
      required: [duration_s, joints]
      description: |
        A static pose, and the time to move into it from the previous pose. Joints that are
        not named keep their previous angle.
      properties:
        duration_s:
          type: number
          minimum: 0
          maximum: 600
          description: |
            Seconds. Above 0, except for the first keyframe of a primitive, where 0 means as
            fast as the robot's `velocity_fraction` allows.
        joints:
          type: object
          description: Joint name → angle in radians.
          propertyNames:
            pattern: '^[A-Za-z0-9_-]{1,64}$'
          additionalProperties:
            type: number
          examples:
            - {HeadPitch: 0.2, LShoulderPitch: 1.1}
    NewPrimitive:
      type: object
      additionalProperties: false
      required: [name]
      properties:
        name:
          $ref: '#/components/schemas/Name'
        labels:
          type: array
          default: []
          maxItems: 32
          uniqueItems: true
          description: |
            Up to 32 distinct labels. Each is 1 to 64 characters, without leading or
            trailing whitespace.
          items:
            type: string
            minLength: 1
            maxLength: 64
            pattern: '^\S([\s\S]*\S)?$'
        keyframes:
          type: [array, 'null']
          description: Omit (or give null) for a primitive known only through its recordings.
          minItems: 1
          maxItems: 10000
          items:
            $ref: '#/components/schemas/Keyframe'
    Primitive:
      type: object
      additionalProperties: false
      required: [name, labels, keyframes, created_at]
      properties:
        name:
          $ref: '#/components/schemas/Name'
        labels:
          type: array
          items:
            type: string
        keyframes:
          type: [array, 'null']
          description: Null for a primitive known only through its recordings.
          items:
            $ref: '#/components/schemas/Keyframe'
        created_at:
          $ref: '#/components/schemas/Timestamp'
        import:
          $ref: '#/components/schemas/ImportReport'
    ImportReport:
      type: object
      additionalProperties: false
      required: [format, poses, clamps, dropped_joints]
      description: |
        Only in the answer to a file import: what was read and what was changed to fit the
        robot's model.
      properties:
        format:
          type: string
          enum: [webots_motion, choregraphe_python, choregraphe_xar]
        poses:
          type: integer
          minimum: 1
          description: Keyframes read from the file.
        clamps:
          type: array
          items:
            $ref: '#/components/schemas/Clamp'
        dropped_joints:
          type: array
          description: Joints of the NAO that this model lacks, left out of every keyframe.
          items:
            type: string
    Clamp:
      type: object
      additionalProperties: false
      required: [pose, pose_name, joint, from, to, reason]
      description: One angle an import changed.
      properties:
        pose:
          type: integer
          minimum: 0
          description: Index of the pose (keyframe) in the file, from 0.
        pose_name:
          type: string
        joint:
          type: string
        from:
          type: number
          description: The angle in the file (after unit conversion), in radians.
        to:
          type: number
          description: The angle stored.
        reason:
          type: string
          enum: [joint_limit, hip_yaw_pitch_coupling]
          description: |
            `joint_limit`: past the joint's limits on the model, set to the nearest limit.
            `hip_yaw_pitch_coupling`: RHipYawPitch set to LHipYawPitch, the same motor.
    PrimitivePage:
      type: object
      additionalProperties: false
      required: [items, next_cursor]
      properties:
        items:
          type: array
          items:
            $ref: '#/components/schemas/Primitive'
        next_cursor:
          type: [string, 'null']
          description: Pass this as `cursor` to get the next page; null on the last page.
    RecordingKey:
      description: |
        What a recording is of. `single` and `start_single` name one primitive;
        `interpolation` names an ordered pair of two different primitives.
      oneOf:
        - type: object
          additionalProperties: false
          required: [kind, primitive]
          properties:
            kind:
              type: string
              enum: [single, start_single]
            primitive:
              $ref: '#/components/schemas/Name'
        - type: object
          additionalProperties: false
          required: [kind, from, to]
          properties:
            kind:
              type: string
              const: interpolation
            from:
              $ref: '#/components/schemas/Name'
            to:
              $ref: '#/components/schemas/Name'
      examples:
        - {kind: single, primitive: A}
        - {kind: interpolation, from: A, to: B}
    RecordingUpload:
      type: object
      additionalProperties: false
      description: |
        One iteration of a recording, uploaded as JSON. `single` and `start_single` name
        `primitive`; `interpolation` names `from` and `to` (two different primitives).
       
      required: [kind, angle_x, angle_y]
      properties:
        kind:
          $ref: '#/components/schemas/RecordingKind'
        primitive:
          $ref: '#/components/schemas/Name'
        from:
          $ref: '#/components/schemas/Name'
        to:
          $ref: '#/components/schemas/Name'
        sample_rate_hz:
          type: number
          exclusiveMinimum: 0
          description: Optional. If given, it must equal the robot's `sample_rate_hz`.
        angle_x:
          type: array
          minItems: 1
          maxItems: 1000000
          description: Body angle X per sample, in radians.
          items:
            type: number
        angle_y:
          type: array
          minItems: 1
          maxItems: 1000000
          description: Body angle Y per sample, in radians. It must have as many samples as angle_x.
          items:
            type: number
      if:
        required: [kind]
        properties:
          kind:
            const: interpolation
      then:
        required: [from, to]
        not:
          required: [primitive]
      else:
        required: [primitive]
        not:
          anyOf:
            - required: [from]
            - required: [to]
      examples:
        - kind: single
          primitive: wave
          angle_x: [0.01, 0.012, 0.015]
          angle_y: [-0.03, -0.029, -0.027]
    RecordingSummary:
      type: object
      additionalProperties: false
      description: |
        A recording without its samples. The key's fields (`kind`, and either `primitive` or
        `from`/`to`) appear at the top level.
      required: [id, kind, iteration, sample_rate_hz, samples, duration_s, source, seed, created_at]
      properties:
        id:
          type: integer
          format: int64
        kind:
          $ref: '#/components/schemas/RecordingKind'
        primitive:
          $ref: '#/components/schemas/Name'
        from:
          $ref: '#/components/schemas/Name'
        to:
          $ref: '#/components/schemas/Name'
        iteration:
          type: integer
          minimum: 1
          description: The number of this recording among the iterations of its key.
        sample_rate_hz:
          type: number
          exclusiveMinimum: 0
        samples:
          type: integer
          minimum: 1
        duration_s:
          type: number
          minimum: 0
          description: (samples − 1) / sample_rate_hz.
        source:
          $ref: '#/components/schemas/Source'
        seed:
          type: [integer, 'null']
          format: int64
          minimum: 0
          description: |
            The simulation seed of a simulated recording (the seed of its iteration); null
            for an uploaded one. Simulating with the same seed gives the same samples.
        created_at:
          $ref: '#/components/schemas/Timestamp'
        warnings:
          type: array
          items:
            type: string
          description: |
            Only in the answer of an upload (always there, possibly empty): sentences about
            its samples, such as a primitive alone that falls.
      if:
        required: [kind]
        properties:
          kind:
            const: interpolation
      then:
        required: [from, to]
        not:
          required: [primitive]
      else:
        required: [primitive]
        not:
          anyOf:
            - required: [from]
            - required: [to]
    Recording:
      type: object
      additionalProperties: false
      description: A recording with its samples. It has the summary's fields plus `angle_x` and `angle_y`.
      required: [id, kind, iteration, sample_rate_hz, samples, duration_s, source, seed, created_at, angle_x, angle_y]
      properties:
        id:
          type: integer
          format: int64
        kind:
          $ref: '#/components/schemas/RecordingKind'
        primitive:
          $ref: '#/components/schemas/Name'
        from:
          $ref: '#/components/schemas/Name'
        to:
          $ref: '#/components/schemas/Name'
        iteration:
          type: integer
          minimum: 1
        sample_rate_hz:
          type: number
          exclusiveMinimum: 0
        samples:
          type: integer
          minimum: 1
        duration_s:
          type: number
          minimum: 0
          description: (samples − 1) / sample_rate_hz.
        source:
          $ref: '#/components/schemas/Source'
        seed:
          type: [integer, 'null']
          format: int64
          minimum: 0
          description: |
            The simulation seed of a simulated recording (the seed of its iteration); null
            for an uploaded one. Simulating with the same seed gives the same samples.
        created_at:
          $ref: '#/components/schemas/Timestamp'
        angle_x:
          type: array
          description: Body angle X per sample, in radians.
          items:
            type: number
        angle_y:
          type: array
          description: Body angle Y per sample, in radians.
          items:
            type: number
      if:
        required: [kind]
        properties:
          kind:
            const: interpolation
      then:
        required: [from, to]
        not:
          required: [primitive]
      else:
        required: [primitive]
        not:
          anyOf:
            - required: [from]
            - required: [to]
    RecordingPage:
      type: object
      additionalProperties: false
      required: [items, next_cursor]
      properties:
        items:
          type: array
          items:
            $ref: '#/components/schemas/RecordingSummary'
        next_cursor:
          type: [string, 'null']
          description: Pass this as `cursor` to get the next page; null on the last page.
    Coverage:
      type: object
      additionalProperties: false
      required: [primitives, interpolations, missing, falls_alone, complete]
      properties:
        primitives:
          type: array
          description: |
            Per primitive, how many `single` and `start_single` iterations are recorded, and
            how many of them pass the default fall threshold (1 rad on angle Y) on their own.
          items:
            type: object
            additionalProperties: false
            required: [name, single, start_single, single_falling, start_single_falling]
            properties:
              name:
                $ref: '#/components/schemas/Name'
              single:
                type: integer
                minimum: 0
              start_single:
                type: integer
                minimum: 0
              single_falling:
                type: integer
                minimum: 0
              start_single_falling:
                type: integer
                minimum: 0
        interpolations:
          type: array
          description: Per ordered pair of distinct primitives, how many interpolation iterations are recorded.
          items:
            type: object
            additionalProperties: false
            required: [from, to, interpolation]
            properties:
              from:
                $ref: '#/components/schemas/Name'
              to:
                $ref: '#/components/schemas/Name'
              interpolation:
                type: integer
                minimum: 0
        missing:
          type: array
          description: Every key without any recording.
          items:
            $ref: '#/components/schemas/RecordingKey'
        falls_alone:
          type: array
          description: |
            Every `single` and `start_single` recording whose angle passes the default fall
            threshold, in the library's order, each with the warning its upload answered:
            the paper takes each primitive alone to stand, so these make every sequence
            through their primitive be predicted to fall.
          items:
            type: object
            additionalProperties: false
            required: [id, kind, primitive, warning]
            properties:
              id:
                type: integer
                format: int64
              kind:
                type: string
                enum: [single, start_single]
              primitive:
                $ref: '#/components/schemas/Name'
              warning:
                type: string
        complete:
          type: boolean
          description: True when `missing` is empty.
    PredictionParams:
      type: object
      additionalProperties: false
      description: The tunable constants of the prediction. Absent fields take the paper's defaults.
      properties:
        inertial_multiplier:
          type: number
          minimum: 0
          maximum: 1000
          default: 90
          description: inertialMultiplier, which scales the acceleration's effect on the step multiplier.
        fallen_threshold:
          type: number
          exclusiveMinimum: 0
          default: 1.0
          description: fallenThresh. A predicted body angle whose magnitude exceeds it (in radians) counts as a fall.
        acc_threshold:
          type: number
          minimum: 0
          default: 0.005
          description: accThres. Accelerations of smaller magnitude count as zero.
        step_multiplier_dec:
          type: number
          minimum: 0
          default: 0.001
          description: stepMultiplierDec, how much the step multiplier decays at (near) zero acceleration.
        axis:
          type: string
          enum: [x, y, both]
          default: y
          description: Which body angle to predict. With `both`, a sequence falls if either axis falls.
    Generate:
      type: object
      additionalProperties: false
      required: [labels]
      description: |
        Asks for every sequence that expresses each label exactly once, with one primitive
        per label, where no two neighbours share a label.
      properties:
        labels:
          type: array
          minItems: 1
          maxItems: 64
          uniqueItems: true
          description: |
            Distinct labels, each carried by at least one primitive. At most 12 with
            `order: any` and 64 with `order: fixed`.
          items:
            type: string
        order:
          type: string
          enum: [any, fixed]
          default: any
          description: '`any`: the labels in every order. `fixed`: only in the given order.'
    PredictionRequest:
      type: object
      additionalProperties: false
      description: Give exactly one of `sequences` and `generate`.
      properties:
        sequences:
          type: array
          minItems: 1
          maxItems: 100000
          description: The sequences to predict. None may contain a primitive directly followed by itself.
          items:
            type: array
            minItems: 1
            maxItems: 1000
            items:
              $ref: '#/components/schemas/Name'
        generate:
          $ref: '#/components/schemas/Generate'
        params:
          $ref: '#/components/schemas/PredictionParams'
        include_trajectories:
          type: boolean
          default: false
          description: Return the per-sample trajectories as well. This is allowed for at most 1000 sequences.
        missing:
          type: string
          enum: [fail, simulate]
          default: fail
          description: |
            What to do when needed recordings are missing. `fail`: answer 422
            `missing-recordings`. `simulate`: queue simulation jobs for them and answer 202.
        iterations:
          type: integer
          minimum: 1
          maximum: 100
          description: |
            Only allowed with `missing: simulate` (422 otherwise): how many recordings each
            missing key is filled up to (10 when omitted).
        fields:
          type: array
          minItems: 1
          uniqueItems: true
          description: |
            The keys each result has, and only those (every key when omitted). A planner scoring
            many candidates asks for `[falls, p_fall]`. Without `p_fall`, `calibrated`,
            `fall_time_interval_s` and `unsure` the ensemble's other lanes are not predicted,
            so the batch costs what Algorithm 1 alone does. An unknown name is a 400 that lists
            the valid ones; a trajectory key without `include_trajectories` (angle X's without
            `axis: both`) is a 422.
          items:
            $ref: '#/components/schemas/ResultField'
      if:
        required: [sequences]
      then:
        not:
          required: [generate]
      else:
        required: [generate]
    EffectiveParams:
      type: object
      additionalProperties: false
      description: The parameters the prediction ran with, with the defaults filled in.
      required: [inertial_multiplier, fallen_threshold, acc_threshold, step_multiplier_dec, axis]
      properties:
        inertial_multiplier:
          type: number
        fallen_threshold:
          type: number
        acc_threshold:
          type: number
        step_multiplier_dec:
          type: number
        axis:
          type: string
          enum: [x, y, both]
    ResultField:
      type: string
      enum: [sequence, falls, peak_abs_angle, first_fall_time_s, fall_axis, p_fall, calibrated, fall_time_interval_s, margin_rad, first_unsafe_segment, unsure, predicted, stitched, predicted_x, stitched_x]
      description: A key of a prediction result, as `fields` names it.
    UnsafeSegment:
      type: object
      additionalProperties: false
      required: [index, name]
      description: The part of the stitched trajectory in which the prediction first passes the threshold.
      properties:
        index:
          type: integer
          minimum: 1
          description: |
            Its position among the parts Fig. 2 marks: 0 is `single_{P1}` (never checked), then
            per later primitive its interpolation (odd) and its `start_single` part (even).
        name:
          type: string
          description: The primitive of a `start_single` part, or `from-to` for an interpolation.
    PredictionResult:
      type: object
      additionalProperties: false
      description: |
        Every key below unless the request's `fields` named some: then exactly those.
        docs/calibration.md says how `p_fall` and `unsure` are computed and what they scored.
      properties:
        sequence:
          type: array
          items:
            $ref: '#/components/schemas/Name'
        falls:
          type: boolean
          description: |
            Whether a predicted body angle after the `single_{P1}` part passes
            `fallen_threshold` (on either axis with `axis: both`).
        peak_abs_angle:
          type: number
          minimum: 0
          description: |
            The largest |angle| of the predicted trajectory, including the `single_{P1}`
            part. With `axis: both` it is the maximum over both axes.
        first_fall_time_s:
          type: [number, 'null']
          minimum: 0
          description: |
            When the prediction first passes the threshold, in seconds from the first sample
            of `single_{P1}`. Null when the sequence does not fall.
        fall_axis:
          description: Which axis fell first (`x` on a tie). Null when the sequence does not fall.
          oneOf:
            - $ref: '#/components/schemas/FallAxis'
            - type: 'null'
        p_fall:
          type: number
          minimum: 0
          maximum: 1
          description: |
            The probability that the sequence falls, from the ensemble over every recorded
            iteration of every key and, when the robot has trials, calibrated on them. At
            least 0.001 when `falls`, at most 0.999 when not.
        calibrated:
          type: boolean
          description: Whether `p_fall` was calibrated on the robot's trials (false without any).
        fall_time_interval_s:
          type: [array, 'null']
          minItems: 2
          maxItems: 2
          items:
            type: number
            minimum: 0
          description: |
            `[earliest, latest]` seconds from the start at which the ensemble's lanes that fall
            (Algorithm 1's included) first pass the threshold. Null when none falls.
        margin_rad:
          type: number
          description: '`fallen_threshold` minus `peak_abs_angle`: positive is room to spare.'
        first_unsafe_segment:
          description: Where the prediction first passes the threshold; null exactly when `falls` is false.
          oneOf:
            - $ref: '#/components/schemas/UnsafeSegment'
            - type: 'null'
        unsure:
          type: boolean
          description: |
            Whether the answer should not be trusted as a bit: `p_fall` lies in [0.06, 0.85],
            or between a third and two thirds of the ensemble's lanes fall.
        predicted:
          type: array
          description: |
            Only with include_trajectories. The predicted body angle per sample, including
            `single_{P1}`. With `axis: both` this is angle Y.
          items:
            type: number
        stitched:
          type: array
          description: |
            Only with include_trajectories. The stitched recordings, with the same length as
            `predicted`. With `axis: both` this is angle Y.
          items:
            type: number
        predicted_x:
          type: array
          description: 'Only with include_trajectories and `axis: both`. Like `predicted`, for angle X.'
          items:
            type: number
        stitched_x:
          type: array
          description: 'Only with include_trajectories and `axis: both`. Like `stitched`, for angle X.'
          items:
            type: number
    PredictionResponse:
      type: object
      additionalProperties: false
      required: [results, params]
      properties:
        results:
          type: array
          description: One result per sequence, in request order (enumeration order for `generate`).
          items:
            $ref: '#/components/schemas/PredictionResult'
        params:
          $ref: '#/components/schemas/EffectiveParams'
    SearchRequest:
      type: object
      additionalProperties: false
      required: [labels]
      properties:
        labels:
          type: array
          minItems: 1
          maxItems: 64
          uniqueItems: true
          description: |
            Distinct labels, each carried by at least one primitive that is not excluded. At
            most 12 with `order: any` and 64 with `order: fixed`.
          items:
            type: string
        order:
          type: string
          enum: [any, fixed]
          default: any
          description: '`any`: the labels in every order. `fixed`: only in the given order.'
        k:
          type: integer
          minimum: 1
          maximum: 1000
          default: 10
          description: How many sequences to return at most.
        params:
          $ref: '#/components/schemas/PredictionParams'
        exclude_primitives:
          type: array
          default: []
          description: Primitives no candidate may use.
          items:
            $ref: '#/components/schemas/Name'
        max_prefixes:
          type: integer
          minimum: 1
          maximum: 4000000
          default: 1000000
          description: The most prefixes the search may predict before answering with what it found.
    RepairRequest:
      type: object
      additionalProperties: false
      required: [sequence]
      properties:
        sequence:
          type: array
          minItems: 1
          maxItems: 1000
          description: The sequence to repair. It need not fall; it is never among the repairs.
          items:
            $ref: '#/components/schemas/Name'
        labels:
          type: array
          items:
            type: string
          description: |
            The label each position expresses (one per primitive of `sequence`, each carried
            by it). By default each primitive's only label.
        order:
          type: string
          enum: [any, fixed]
          default: any
        k:
          type: integer
          minimum: 1
          maximum: 100
          default: 3
        params:
          $ref: '#/components/schemas/PredictionParams'
        max_prefixes:
          type: integer
          minimum: 1
          maximum: 400000
          default: 100000
    Repair:
      type: object
      additionalProperties: false
      required: [sequence, p_fall, peak_abs_angle, margin_rad, unsure]
      properties:
        sequence:
          type: array
          items:
            $ref: '#/components/schemas/Name'
        p_fall:
          type: number
          minimum: 0
          maximum: 1
          description: Its probability of falling, as a prediction would give it.
        peak_abs_angle:
          type: number
          minimum: 0
          description: Largest |angle| of its predicted trajectories over the watched axes.
        margin_rad:
          type: number
          description: '`fallen_threshold` minus `peak_abs_angle` (positive: it stands).'
        unsure:
          type: boolean
          description: As a prediction's `unsure`.
    RepairResponse:
      type: object
      additionalProperties: false
      required: [repairs, reason, missing, labels, calibrated, candidates, explored, exhausted, params]
      properties:
        repairs:
          type: array
          description: At most `k` other sequences of the task that stand, best first.
          items:
            $ref: '#/components/schemas/Repair'
        reason:
          type: [string, 'null']
          description: Why there are fewer than `k` repairs; null when there are `k`.
        missing:
          type: array
          description: The recordings the task's candidates need that the robot lacks.
          items:
            $ref: '#/components/schemas/RecordingKey'
        labels:
          type: array
          description: The task, the sequence's labels in its order.
          items:
            type: string
        calibrated:
          type: boolean
          description: Whether `p_fall` was calibrated on the robot's trials.
        candidates:
          type: integer
          minimum: 0
          description: How many candidates the task has, the sequence itself included (saturating at 2^64 − 1).
        explored:
          type: integer
          minimum: 0
          description: How many prefixes the search predicted.
        exhausted:
          type: boolean
          description: Whether the search finished, so that `repairs` are exactly the best.
        params:
          $ref: '#/components/schemas/EffectiveParams'
    SearchResponse:
      type: object
      additionalProperties: false
      required: [results, candidates, explored, exhausted, max_prefixes, params]
      properties:
        results:
          type: array
          description: At most `k` candidates that do not fall, lowest peak first.
          items:
            $ref: '#/components/schemas/SearchResult'
        candidates:
          type: integer
          minimum: 0
          description: How many candidates the task has (saturating at 2^64 − 1).
        explored:
          type: integer
          minimum: 0
          description: How many prefixes the search predicted.
        exhausted:
          type: boolean
          description: |
            Whether the search finished, so that `results` are exactly the best (or every
            candidate that does not fall, when fewer than `k`). False when `max_prefixes`
            stopped it first.
        max_prefixes:
          type: integer
          description: The budget the search ran with.
        params:
          $ref: '#/components/schemas/EffectiveParams'
    SearchResult:
      type: object
      additionalProperties: false
      required: [sequence, peak_abs_angle, falls]
      properties:
        sequence:
          type: array
          items:
            $ref: '#/components/schemas/Name'
        peak_abs_angle:
          type: number
          description: Largest |angle| of the predicted trajectories over the watched axes, the recorded single of the first primitive included.
        falls:
          type: boolean
          const: false
    SimulationRequest:
      type: object
      additionalProperties: false
      description: |
        Either a fill (`fill: missing`, which names no primitives) or one job (`kind` with
        exactly the fields of its kind: `primitive` for `single` and `start_single`, `from`
        and `to` for `interpolation`, `sequence` for `sequence`). The server treats null
        like an absent field.
      properties:
        fill:
          type: string
          const: missing
          description: |
            Top up every simulatable recording key of the robot to `iterations`
            recordings, counting stored recordings and queued or running jobs.
        kind:
          $ref: '#/components/schemas/JobKind'
        primitive:
          $ref: '#/components/schemas/Name'
        from:
          $ref: '#/components/schemas/Name'
        to:
          $ref: '#/components/schemas/Name'
        sequence:
          type: array
          minItems: 1
          maxItems: 1000
          description: The primitives of a `sequence` job, in order. None may directly follow itself.
          items:
            $ref: '#/components/schemas/Name'
        iterations:
          type: integer
          minimum: 1
          maximum: 100
          description: |
            For a job, how many iterations it runs (default 10, or 1 for `sequence`). For a
            fill, how many recordings each key is filled up to (default 10).
        seed:
          type: integer
          minimum: 0
          maximum: 18446744073709551615
          description: |
            An unsigned 64-bit seed for the perturbations. The same seed gives the same
            recordings. Without it the server picks one.
      if:
        required: [fill]
      then:
        not:
          anyOf:
            - required: [kind]
            - required: [primitive]
            - required: [from]
            - required: [to]
            - required: [sequence]
      else:
        required: [kind]
        if:
          properties:
            kind:
              enum: [single, start_single]
        then:
          required: [primitive]
          not:
            anyOf:
              - required: [from]
              - required: [to]
              - required: [sequence]
        else:
          if:
            properties:
              kind:
                const: interpolation
          then:
            required: [from, to]
            not:
              anyOf:
                - required: [primitive]
                - required: [sequence]
          else:
            required: [sequence]
            not:
              anyOf:
                - required: [primitive]
                - required: [from]
                - required: [to]
      examples:
        - {fill: missing, iterations: 10, seed: 7}
        - {kind: interpolation, from: wave, to: bow, iterations: 5}
        - {kind: sequence, sequence: [wave, bow, clap]}
    JobKind:
      type: string
      enum: [single, start_single, interpolation, sequence]
      description: |
        What a simulation job executes. `single`, `start_single` and `interpolation` record
        that recording kind (see RecordingKind); `sequence` executes a whole sequence and
        stores trials.
    JobStatus:
      type: string
      enum: [queued, running, succeeded, failed, cancelled]
      description: |
        A job's life: `queued` → `running` → `succeeded` or `failed`. A queued or running
        job can become `cancelled`. A running job interrupted by a shutdown or crash goes
        back to `queued`.
    Job:
      type: object
      additionalProperties: false
      required: [id, robot, kind, primitives, iterations, completed, progress, status, error, attempts, waiting_for_storage, seed, created_at, started_at, finished_at]
      properties:
        id:
          type: integer
          format: int64
        robot:
          $ref: '#/components/schemas/Name'
        kind:
          $ref: '#/components/schemas/JobKind'
        primitives:
          type: array
          minItems: 1
          description: |
            The primitives the job executes: `[P]` for `single` and `start_single`,
            `[from, to]` for `interpolation`, the whole sequence for `sequence`.
          items:
            $ref: '#/components/schemas/Name'
        iterations:
          type: integer
          minimum: 1
          maximum: 100
          description: How many iterations the job runs in all.
        completed:
          type: integer
          minimum: 0
          description: How many iterations are stored so far (at most `iterations`).
        progress:
          type: number
          minimum: 0
          maximum: 1
          description: completed / iterations.
        status:
          $ref: '#/components/schemas/JobStatus'
        error:
          type: [string, 'null']
          description: Why a failed job failed; null otherwise.
        seed:
          type: integer
          format: int64
          description: |
            The job's seed, from which each iteration's seed is derived. It is the
            request's `seed` read as a signed 64-bit integer (so a request seed above
            2^63 − 1 shows as negative), or for a fill a seed derived from it.
        created_at:
          $ref: '#/components/schemas/Timestamp'
        started_at:
          type: [string, 'null']
          format: date-time
          description: When a worker first took the job; null while it has never run.
        finished_at:
          type: [string, 'null']
          format: date-time
          description: When the job succeeded, failed or was cancelled; null before.
        attempts:
          type: integer
          minimum: 0
          description: |
            How many times storing an iteration failed (a full disk, say). A failure that may
            pass (disk full, connection lost, a lock or statement timeout, a serialization
            failure) is tried again 1, 2, 4 … s later, at most a minute apart, with the
            simulated iteration kept, while the job's lease holds and for at most the server's
            `--storage-retry-seconds` (an hour by default) from the first failure in a row;
            `waiting_for_storage` says so meanwhile. Any other failure fails the job at once.
        waiting_for_storage:
          description: |
            While the running job's store keeps failing with an error that may pass: since
            when, the last error, and when it is tried next; null otherwise. The process
            running the job shows it even when the database cannot take it; another replica
            shows it once the database has it.
          oneOf:
            - $ref: '#/components/schemas/StorageWait'
            - type: 'null'
    StorageWait:
      type: object
      additionalProperties: false
      description: A running job's store that fails with an error that may pass, tried again.
      required: [since, last_error, next_attempt_at]
      properties:
        since:
          type: string
          format: date-time
          description: When the first of the failures in a row happened.
        last_error:
          type: string
          description: The last failure, as the database reported it.
        next_attempt_at:
          type: string
          format: date-time
          description: When the store is tried next.
    JobPage:
      type: object
      additionalProperties: false
      required: [items, next_cursor, progress]
      properties:
        items:
          type: array
          items:
            $ref: '#/components/schemas/Job'
        next_cursor:
          type: [string, 'null']
          description: Pass this as `cursor` to get the next page; null on the last page.
        progress:
          $ref: '#/components/schemas/JobsProgress'
          description: Over every job the filters match, not only this page's.
    QueuedJobs:
      type: object
      additionalProperties: false
      required: [jobs, progress, jobs_url]
      properties:
        jobs:
          type: array
          description: The jobs just queued, each with status `queued`. Possibly empty.
          items:
            $ref: '#/components/schemas/Job'
        progress:
          $ref: '#/components/schemas/JobsProgress'
        jobs_url:
          type: [string, 'null']
          description: |
            `GET` it for exactly these jobs (by `first_job` and `last_job`: a request's jobs
            are queued together, so their ids are a range of the robot's) and their overall
            `progress` as they run; null when nothing was queued.
          examples:
            - /v1/robots/nao/jobs?first_job=12&last_job=41
        detail:
          type: string
          description: Only when nothing was queued, why (a fill with nothing missing).
    JobsProgress:
      type: object
      additionalProperties: false
      description: How far a set of jobs got, summed over all of them.
      required: [jobs, completed, iterations, fraction]
      properties:
        jobs:
          type: integer
          minimum: 0
        completed:
          type: integer
          minimum: 0
          description: Iterations stored.
        iterations:
          type: integer
          minimum: 0
          description: Iterations asked for.
        fraction:
          type: number
          minimum: 0
          maximum: 1
          description: completed / iterations; 1 when there is nothing to do.
    NewTrial:
      type: object
      additionalProperties: false
      description: |
        The outcome of one execution of a whole sequence.
      required: [sequence, fell]
      properties:
        sequence:
          type: array
          minItems: 1
          description: The executed primitives, in order. Each must be a primitive of the robot.
          items:
            $ref: '#/components/schemas/Name'
        fell:
          type: boolean
        fall_time_s:
          type: number
          minimum: 0
          description: Only when `fell` is true. When the robot fell, in seconds from the start of the execution.
        angle_x:
          type: array
          minItems: 1
          maxItems: 1000000
          description: Optional, with angle_y. Body angle X per sample at the robot's sample rate, in radians.
          items:
            type: number
        angle_y:
          type: array
          minItems: 1
          maxItems: 1000000
          description: Optional, with angle_x. Body angle Y per sample, in radians. It must have as many samples as angle_x.
          items:
            type: number
      dependentRequired:
        angle_x: [angle_y]
        angle_y: [angle_x]
      not:
        required: [fall_time_s]
        properties:
          fell:
            const: false
      examples:
        - sequence: [wave, bow, clap]
          fell: true
          fall_time_s: 3.42
    Trial:
      type: object
      additionalProperties: false
      description: A trial without its body angles.
      required: [id, sequence, fell, fall_time_s, source, seed, job_id, samples, sample_rate_hz, created_at]
      properties:
        id:
          type: integer
          format: int64
        sequence:
          type: array
          minItems: 1
          items:
            $ref: '#/components/schemas/Name'
        fell:
          type: boolean
        fall_time_s:
          type: [number, 'null']
          minimum: 0
          description: |
            When the robot fell, in seconds from the start of the execution (for simulated
            trials, the time of the first sample beyond the simulator's fall threshold).
            Null when it did not fall or no time was given.
        source:
          $ref: '#/components/schemas/Source'
        seed:
          type: [integer, 'null']
          format: int64
          minimum: 0
          description: The seed of the iteration that simulated the trial; null for an uploaded trial.
        job_id:
          type: [integer, 'null']
          format: int64
          description: The `sequence` job that simulated the trial; null for an uploaded trial.
        samples:
          type: [integer, 'null']
          minimum: 1
          description: How many body-angle samples the trial holds; null when it has none.
        sample_rate_hz:
          type: [number, 'null']
          exclusiveMinimum: 0
          description: The sample rate of the body angles; null when the trial has none.
        created_at:
          $ref: '#/components/schemas/Timestamp'
    TrialWithAngles:
      type: object
      additionalProperties: false
      description: A trial with its body angles. It has the Trial fields plus `angle_x` and `angle_y`.
      required: [id, sequence, fell, fall_time_s, source, seed, job_id, samples, sample_rate_hz, created_at, angle_x, angle_y]
      properties:
        id:
          type: integer
          format: int64
        sequence:
          type: array
          minItems: 1
          items:
            $ref: '#/components/schemas/Name'
        fell:
          type: boolean
        fall_time_s:
          type: [number, 'null']
          minimum: 0
          description: When the robot fell, in seconds from the start of the execution; null when it did not fall or no time was given.
        source:
          $ref: '#/components/schemas/Source'
        seed:
          type: [integer, 'null']
          format: int64
          minimum: 0
          description: The seed of the iteration that simulated the trial; null for an uploaded trial.
        job_id:
          type: [integer, 'null']
          format: int64
          description: The `sequence` job that simulated the trial; null for an uploaded trial.
        samples:
          type: [integer, 'null']
          minimum: 1
          description: How many body-angle samples the trial holds; null when it has none.
        sample_rate_hz:
          type: [number, 'null']
          exclusiveMinimum: 0
          description: The sample rate of the body angles; null when the trial has none.
        created_at:
          $ref: '#/components/schemas/Timestamp'
        angle_x:
          type: [array, 'null']
          description: Body angle X per sample, in radians; null when the trial has no body angles.
          items:
            type: number
        angle_y:
          type: [array, 'null']
          description: Body angle Y per sample, in radians; null when the trial has no body angles.
          items:
            type: number
    TrialPage:
      type: object
      additionalProperties: false
      required: [items, next_cursor]
      properties:
        items:
          type: array
          items:
            $ref: '#/components/schemas/Trial'
        next_cursor:
          type: [string, 'null']
          description: Pass this as `cursor` to get the next page; null on the last page.
    EvaluationParams:
      type: object
      additionalProperties: false
      description: |
        The prediction parameters of an evaluation: PredictionParams without
        `inertial_multiplier`, which an evaluation sweeps in `inertial_multipliers` (giving
        it here is 422 `invalid-input`). Absent fields take the paper's defaults.
      properties:
        fallen_threshold:
          type: number
          exclusiveMinimum: 0
          default: 1.0
          description: fallenThresh. A predicted body angle whose magnitude exceeds it (in radians) counts as a fall.
        acc_threshold:
          type: number
          minimum: 0
          default: 0.005
          description: accThres. Accelerations of smaller magnitude count as zero.
        step_multiplier_dec:
          type: number
          minimum: 0
          default: 0.001
          description: stepMultiplierDec, how much the step multiplier decays at (near) zero acceleration.
        axis:
          type: string
          enum: [x, y, both]
          default: y
          description: Which body angle to predict. With `both`, a sequence falls if either axis falls.
    TrialSource:
      type: string
      enum: [simulated, uploaded, any]
      description: Which trials an evaluation counts as the truth; `any` counts both.
    EvaluationRequest:
      type: object
      additionalProperties: false
      properties:
        inertial_multipliers:
          type: array
          minItems: 1
          maxItems: 100
          default: [10, 20, 30, 40, 50, 60, 70, 80, 90, 100]
          description: The inertial multipliers to score, each from 0 to 1000. The default is the paper's sweep.
          items:
            type: number
            minimum: 0
            maximum: 1000
        params:
          $ref: '#/components/schemas/EvaluationParams'
        source:
          $ref: '#/components/schemas/TrialSource'
          default: any
        target_recall:
          type: number
          exclusiveMinimum: 0
          maximum: 1
          default: 1
          description: The recall the recommended multiplier must reach.
        holdout_folds:
          type: integer
          minimum: 2
          description: |
            Also calibrate on held-out sequences: the sequences are dealt to this many folds
            (falling ones first, in name order, then standing ones, so every fold gets its
            share of both); for each fold the multiplier is chosen on the other folds as
            `recommended_inertial_multiplier` is (the highest recall, then precision, when
            none reaches `target_recall`) and scored on the fold. At most one fold per
            sequence (422 beyond). Absent: no held-out calibration.
    EvaluationScores:
      type: object
      additionalProperties: false
      description: Confusion counts over the distinct sequences, with precision and recall.
      required: [precision, recall, tp, fp, fn, tn]
      properties:
        precision:
          type: [number, 'null']
          minimum: 0
          maximum: 1
          description: TP / (TP + FP); null when no sequence is predicted to fall.
        recall:
          type: [number, 'null']
          minimum: 0
          maximum: 1
          description: TP / (TP + FN); null when no sequence fell.
        tp:
          type: integer
          minimum: 0
          description: Sequences predicted to fall that fell.
        fp:
          type: integer
          minimum: 0
          description: Sequences predicted to fall that did not fall.
        fn:
          type: integer
          minimum: 0
          description: Sequences predicted to stand that fell.
        tn:
          type: integer
          minimum: 0
          description: Sequences predicted to stand that did not fall.
    EvaluationPoint:
      type: object
      additionalProperties: false
      description: The scores of one inertial multiplier.
      required: [inertial_multiplier, precision, recall, tp, fp, fn, tn]
      properties:
        inertial_multiplier:
          type: number
        precision:
          type: [number, 'null']
          minimum: 0
          maximum: 1
          description: TP / (TP + FP); null when no sequence is predicted to fall.
        recall:
          type: [number, 'null']
          minimum: 0
          maximum: 1
          description: TP / (TP + FN); null when no sequence fell.
        tp:
          type: integer
          minimum: 0
        fp:
          type: integer
          minimum: 0
        fn:
          type: integer
          minimum: 0
        tn:
          type: integer
          minimum: 0
    SequenceTruth:
      type: object
      additionalProperties: false
      description: What happened to one distinct sequence in the trials of the chosen source.
      required: [sequence, runs, runs_fell, fell, fall_fraction, knife_edge]
      properties:
        sequence:
          type: array
          minItems: 1
          items:
            $ref: '#/components/schemas/Name'
        runs:
          type: integer
          minimum: 1
          description: How many trials executed the sequence.
        runs_fell:
          type: integer
          minimum: 0
          description: How many of them fell.
        fell:
          type: boolean
          description: More than half of the trials fell (runs_fell > runs / 2).
        fall_fraction:
          type: number
          minimum: 0
          maximum: 1
          description: runs_fell / runs.
        knife_edge:
          type: boolean
          description: |
            The fall fraction is between 0.2 and 0.8, both included: the trials do not
            settle the outcome, which the model's uncertainty decides.
    HeldOutFold:
      type: object
      additionalProperties: false
      description: One fold of a held-out calibration, scored with a multiplier chosen without it.
      required: [sequences, chosen_inertial_multiplier, reached_target_recall, precision, recall, tp, fp, fn, tn]
      properties:
        sequences:
          type: array
          items:
            type: array
            items:
              $ref: '#/components/schemas/Name'
        chosen_inertial_multiplier:
          type: number
          description: The multiplier the other folds chose.
        reached_target_recall:
          type: boolean
          description: Whether it reached the target recall on the other folds (if none did, the highest recall was taken).
        precision:
          type: [number, 'null']
          minimum: 0
          maximum: 1
        recall:
          type: [number, 'null']
          minimum: 0
          maximum: 1
        tp:
          type: integer
          minimum: 0
        fp:
          type: integer
          minimum: 0
        fn:
          type: integer
          minimum: 0
        tn:
          type: integer
          minimum: 0
    HeldOut:
      type: object
      additionalProperties: false
      description: A held-out calibration (`holdout_folds`).
      required: [folds, scores, robust_scores]
      properties:
        folds:
          type: array
          minItems: 2
          items:
            $ref: '#/components/schemas/HeldOutFold'
        scores:
          $ref: '#/components/schemas/EvaluationScores'
          description: The folds' counts added up; every sequence predicted once, by a multiplier it did not help choose.
        robust_scores:
          $ref: '#/components/schemas/EvaluationScores'
          description: The same over the sequences that are not knife-edge.
    EffectiveEvaluationParams:
      type: object
      additionalProperties: false
      description: The parameters of an evaluation besides the multiplier, with the defaults filled in.
      required: [fallen_threshold, acc_threshold, step_multiplier_dec, axis]
      properties:
        fallen_threshold:
          type: number
        acc_threshold:
          type: number
        step_multiplier_dec:
          type: number
        axis:
          type: string
          enum: [x, y, both]
    FallAxis:
      type: string
      enum: [x, y]
      description: A body-angle axis a prediction fell on.
    Evaluation:
      type: object
      additionalProperties: false
      description: A stored evaluation of the predictions against a robot's trials.
      required: [id, created_at, robot, source, params, target_recall, sequences, knife_edge_sequences, points, robust_points, recommended_inertial_multiplier, stitch_only, holdout]
      properties:
        id:
          type: integer
          format: int64
        created_at:
          $ref: '#/components/schemas/Timestamp'
        robot:
          $ref: '#/components/schemas/Name'
        source:
          $ref: '#/components/schemas/TrialSource'
        params:
          $ref: '#/components/schemas/EffectiveEvaluationParams'
        target_recall:
          type: number
          exclusiveMinimum: 0
          maximum: 1
        sequences:
          type: array
          minItems: 1
          description: The truth per distinct sequence, the majority of its trials.
          items:
            $ref: '#/components/schemas/SequenceTruth'
        knife_edge_sequences:
          type: array
          description: The knife-edge sequences, in the order of `sequences`.
          items:
            type: array
            items:
              $ref: '#/components/schemas/Name'
        points:
          type: array
          minItems: 1
          description: One point per requested multiplier, in request order.
          items:
            $ref: '#/components/schemas/EvaluationPoint'
        robust_points:
          type: array
          description: |
            The same points over the sequences that are not knife-edge (empty for
            evaluations stored before it was reported).
          items:
            $ref: '#/components/schemas/EvaluationPoint'
        recommended_inertial_multiplier:
          type: [number, 'null']
          description: |
            The multiplier with the highest precision among the points whose recall is at
            least `target_recall` (the smaller one on a tie); null when none reaches it.
        stitch_only:
          $ref: '#/components/schemas/EvaluationScores'
          description: |
            The baseline: ProFeaSM with the multiplier at 0, i.e. the stitched trajectory
            checked against the threshold. It shows what ProFeaSM adds.
        holdout:
          oneOf:
            - $ref: '#/components/schemas/HeldOut'
            - type: 'null'
          description: The held-out calibration when `holdout_folds` asked for one, else null.
    EvaluationPage:
      type: object
      additionalProperties: false
      required: [items, next_cursor]
      properties:
        items:
          type: array
          items:
            $ref: '#/components/schemas/Evaluation'
        next_cursor:
          type: [string, 'null']
          description: Pass this as `cursor` to get the next page; null on the last page.
    ExperimentRequest:
      type: object
      additionalProperties: false
      properties:
        labels:
          type: array
          minItems: 1
          description: |
            The labels every sequence expresses, one primitive each, in any order. Default:
            every distinct label of the robot's primitives with keyframes.
          items:
            type: string
        iterations:
          type: integer
          minimum: 1
          maximum: 100
          default: 10
          description: |
            m: the iterations each recording key the sequences need is topped up to (at
            most `--max-iterations-per-key`).
        runs:
          type: integer
          minimum: 1
          maximum: 100
          default: 10
          description: Seeded trials per sequence, and runs of each primitive alone.
        fidelity_check:
          type: boolean
          default: false
          description: Re-run the trials at the 1 kHz reference to check their outcomes (30–40 times slower than the trials).
        max_sequences:
          type: integer
          minimum: 1
          maximum: 1000
          default: 100
          description: The most sequences the labels may generate (422 at `/max_sequences` beyond).
        seed:
          type: integer
          minimum: 0
          maximum: 8388607
          description: Every run's seed derives from it; a fresh one when absent.
    ExperimentOptions:
      type: object
      additionalProperties: false
      description: The request's options as resolved, defaults filled in.
      required: [labels, max_sequences, iterations, runs, fidelity_check, seed]
      properties:
        labels:
          type: array
          items:
            type: string
        max_sequences:
          type: integer
        iterations:
          type: integer
        runs:
          type: integer
        fidelity_check:
          type: boolean
        seed:
          type: integer
          format: int64
    ExperimentStage:
      type: string
      enum: [singles, recordings, trials, fidelity, evaluation]
      description: |
        A stage of the protocol, and what its progress counts: `singles` runs of the
        primitives alone, `recordings` and `trials` stored iterations of their jobs,
        `fidelity` reference runs (of at most the trials' runs), `evaluation` one unit.
    Experiment:
      type: object
      additionalProperties: false
      description: An experiment run on a robot's library, with its progress and, once it succeeded, its report.
      required: [id, robot, status, stage, progress, options, error, report, created_at, started_at, finished_at]
      properties:
        id:
          type: integer
          format: int64
        robot:
          $ref: '#/components/schemas/Name'
        status:
          $ref: '#/components/schemas/JobStatus'
        stage:
          oneOf:
            - $ref: '#/components/schemas/ExperimentStage'
            - type: 'null'
          description: The stage it is at, or ended at; null before it started.
        progress:
          type: object
          additionalProperties: false
          required: [done, total]
          description: How far the stage is, in its units; `total` is 0 until the stage knows it.
          properties:
            done:
              type: integer
              minimum: 0
            total:
              type: integer
              minimum: 0
        options:
          $ref: '#/components/schemas/ExperimentOptions'
        error:
          type: [string, 'null']
          description: Why a failed experiment failed; null otherwise.
        report:
          oneOf:
            - $ref: '#/components/schemas/ExperimentReport'
            - type: 'null'
          description: What it found, once it succeeded; null before and otherwise.
        created_at:
          $ref: '#/components/schemas/Timestamp'
        started_at:
          type: [string, 'null']
          format: date-time
          description: When its orchestration started; null before.
        finished_at:
          type: [string, 'null']
          format: date-time
          description: When it succeeded, failed or was cancelled; null before.
    ExperimentPage:
      type: object
      additionalProperties: false
      required: [items, next_cursor]
      properties:
        items:
          type: array
          items:
            $ref: '#/components/schemas/Experiment'
        next_cursor:
          type: [string, 'null']
          description: Pass this as `cursor` to get the next page; null on the last page.
    SingleRuns:
      type: object
      additionalProperties: false
      required: [primitive, runs_fell, runs]
      properties:
        primitive:
          $ref: '#/components/schemas/Name'
        runs_fell:
          type: integer
          minimum: 0
        runs:
          type: integer
          minimum: 1
    SequenceAgreement:
      type: object
      additionalProperties: false
      required: [sequence, runs_fell, runs, reference_runs, reference_runs_fell, same_majority]
      properties:
        sequence:
          type: array
          items:
            $ref: '#/components/schemas/Name'
        runs_fell:
          type: integer
          minimum: 0
        runs:
          type: integer
          minimum: 0
        reference_runs:
          type: integer
          minimum: 0
          description: The first of the same runs made again at the reference, as many as decided its majority.
        reference_runs_fell:
          type: integer
          minimum: 0
        same_majority:
          type: boolean
    FidelityAgreement:
      type: object
      additionalProperties: false
      description: The trials' outcomes against the same runs (seeds, perturbation) at the reference setting.
      required: [reference_step_hz, reference_solver_iterations, runs, same_outcome_runs, same_outcome_fraction, sequences, same_majority_sequences, per_sequence, reference_seconds]
      properties:
        reference_step_hz:
          type: number
        reference_solver_iterations:
          type: integer
        runs:
          type: integer
          minimum: 0
        same_outcome_runs:
          type: integer
          minimum: 0
        same_outcome_fraction:
          type: number
          minimum: 0
          maximum: 1
        sequences:
          type: integer
          minimum: 0
        same_majority_sequences:
          type: integer
          minimum: 0
        per_sequence:
          type: array
          items:
            $ref: '#/components/schemas/SequenceAgreement'
        reference_seconds:
          type: number
          minimum: 0
    ExperimentFigure:
      type: object
      additionalProperties: false
      required: [kind, href]
      description: A figure of the report, as a link to the plot endpoint that draws it.
      properties:
        kind:
          type: string
          enum: [falls, stands, precision_recall]
          description: Fig. 2 of a sequence that falls or one that stands, or Fig. 3 of the evaluation.
        href:
          type: string
          examples: [/v1/robots/nao-1/evaluations/4/plot.svg]
        sequence:
          type: array
          description: The sequence a Fig. 2 shows.
          items:
            $ref: '#/components/schemas/Name'
        fell:
          type: boolean
          description: Whether that sequence fell (the majority of its trials).
    Tally:
      type: object
      additionalProperties: false
      required: [count, of]
      properties:
        count:
          type: integer
          minimum: 0
        of:
          type: integer
          minimum: 0
    RepairRuns:
      type: object
      additionalProperties: false
      required: [sequence, p_fall, runs, runs_fell]
      description: A falling sequence's best repair (held-out calibration), executed in simulation.
      properties:
        sequence:
          type: array
          items:
            $ref: '#/components/schemas/Name'
        p_fall:
          type: number
        runs:
          type: integer
        runs_fell:
          type: integer
    SequenceRisk:
      type: object
      additionalProperties: false
      required: [sequence, fall_fraction, knife_edge, inertial_multiplier, falls, lanes, falling_lanes, score, first_unsafe_segment, p_fall, unsure, repair]
      properties:
        sequence:
          type: array
          items:
            $ref: '#/components/schemas/Name'
        fall_fraction:
          type: number
        knife_edge:
          type: boolean
        inertial_multiplier:
          type: number
          description: The multiplier its held-out fold chose.
        falls:
          type: boolean
          description: Algorithm 1's bit at that multiplier.
        lanes:
          type: integer
        falling_lanes:
          type: integer
        score:
          type: number
          description: The ensemble's score (mean over lanes of the peak's share of the threshold, capped at 2).
        first_unsafe_segment:
          type: [string, 'null']
        p_fall:
          type: number
          description: From a calibration fitted without this sequence's trials.
        unsure:
          type: boolean
        repair:
          oneOf:
            - $ref: '#/components/schemas/RepairRuns'
            - type: 'null'
    RiskReport:
      type: object
      additionalProperties: false
      description: |
        The held-out probabilities of the experiment's sequences, scored against their trials
        (docs/calibration.md): each sequence predicted at its fold's multiplier, calibrated
        without its own trials.
      required: [brier, scores, knife_edge, firm, repairs_standing, falling_without_repair, sequences]
      properties:
        brier:
          type: [number, 'null']
          description: The Brier score of `p_fall` against each sequence's fall fraction.
        scores:
          $ref: '#/components/schemas/EvaluationScores'
        knife_edge:
          $ref: '#/components/schemas/Tally'
        firm:
          $ref: '#/components/schemas/Tally'
        repairs_standing:
          $ref: '#/components/schemas/Tally'
        falling_without_repair:
          type: integer
        sequences:
          type: array
          items:
            $ref: '#/components/schemas/SequenceRisk'
    ExperimentReport:
      type: object
      additionalProperties: false
      description: |
        What an experiment found, as `profeasm experiment charades` reports one condition:
        the library's stability, the truth, and the stored evaluation (whose members are
        those of an Evaluation, its `sequences` in the order the labels generate them).
      required: [model, velocity_fraction, iterations, trial_runs, rule, fidelity, paper_sweep_recommended_inertial_multiplier, singles, singles_stable, falling_sequences, falling_fraction, evaluation_id, robot, source, params, target_recall, sequences, knife_edge_sequences, points, robust_points, recommended_inertial_multiplier, stitch_only, holdout, figures, seconds]
      properties:
        model:
          $ref: '#/components/schemas/Model'
        velocity_fraction:
          type: number
        iterations:
          type: integer
          description: m, as asked (keys that had more iterations use them all).
        trial_runs:
          type: integer
          description: Seeded trials per sequence.
        rule:
          type: string
          description: How the truth is decided, as a sentence.
        fidelity:
          oneOf:
            - $ref: '#/components/schemas/FidelityAgreement'
            - type: 'null'
          description: The reference check, with `fidelity_check` (and jobs not at the reference already); else null.
        paper_sweep_recommended_inertial_multiplier:
          type: [number, 'null']
          description: The recommendation within the paper's 10–100 alone.
        singles:
          type: array
          description: Each primitive alone.
          items:
            $ref: '#/components/schemas/SingleRuns'
        singles_stable:
          type: boolean
          description: No primitive fell alone in any run (the paper's premise).
        falling_sequences:
          type: integer
          minimum: 0
          description: How many sequences fell (the majority of their trials).
        falling_fraction:
          type: number
          minimum: 0
          maximum: 1
        risk:
          $ref: '#/components/schemas/RiskReport'
          description: Absent from the reports of experiments that ended before it existed.
        evaluation_id:
          type: integer
          format: int64
          description: The stored evaluation (`GET …/evaluations/{id}`).
        robot:
          $ref: '#/components/schemas/Name'
        source:
          $ref: '#/components/schemas/TrialSource'
        params:
          $ref: '#/components/schemas/EffectiveEvaluationParams'
        target_recall:
          type: number
        sequences:
          type: array
          items:
            $ref: '#/components/schemas/SequenceTruth'
        knife_edge_sequences:
          type: array
          items:
            type: array
            items:
              $ref: '#/components/schemas/Name'
        points:
          type: array
          items:
            $ref: '#/components/schemas/EvaluationPoint'
        robust_points:
          type: array
          items:
            $ref: '#/components/schemas/EvaluationPoint'
        recommended_inertial_multiplier:
          type: [number, 'null']
        stitch_only:
          $ref: '#/components/schemas/EvaluationScores'
        holdout:
          oneOf:
            - $ref: '#/components/schemas/HeldOut'
            - type: 'null'
        figures:
          type: array
          items:
            $ref: '#/components/schemas/ExperimentFigure'
        seconds:
          type: number
          minimum: 0
          description: Wall time of the orchestration.
    FieldError:
      type: object
      additionalProperties: false
      required: [pointer, detail]
      properties:
        pointer:
          type: string
          description: |
            A JSON Pointer (RFC 6901) into the request body, such as `/sequences/0/2`. For
            CSV uploads the query parameters count as top-level members, and a fault in the
            file's contents has the empty pointer `""`.
        detail:
          type: string
    Problem:
      type: object
      additionalProperties: false
      description: An RFC 9457 problem document.
      required: [type, title, status, detail]
      properties:
        type:
          type: string
          pattern: '^urn:profeasm:problem:[a-z-]+$'
          description: urn:profeasm:problem:<slug>, for example `not-found`, `invalid-input` or `missing-recordings`.
        title:
          type: string
          description: The status's reason phrase.
        status:
          type: integer
          minimum: 400
          maximum: 599
        detail:
          type: string
          description: A sentence about this occurrence.
        errors:
          type: array
          description: Only with type `urn:profeasm:problem:invalid-input`. It lists every offending field.
          items:
            $ref: '#/components/schemas/FieldError'
        missing:
          type: array
          description: Only with type `urn:profeasm:problem:missing-recordings`. It lists every recording key the prediction (or evaluation) needs but the robot lacks.
          items:
            $ref: '#/components/schemas/RecordingKey'
        candidates:
          type: array
          description: Only with type `urn:profeasm:problem:several-motions`. It describes every motion of the imported file, for `timeline` or `part` to choose, or every IMU topic of a bag, for `topic`.
          items:
            oneOf:
              - $ref: '#/components/schemas/TimelineCandidate'
              - $ref: '#/components/schemas/ExportCandidate'
              - $ref: '#/components/schemas/TopicCandidate'
    TimelineCandidate:
      type: object
      additionalProperties: false
      description: A timeline of a `.xar` file that holds motion.
      required: [index, box_path, fps, first_frame, last_frame, joints, line]
      properties:
        index:
          type: integer
          minimum: 1
          description: Its place in document order, what `timeline` takes.
        box_path:
          type: string
          description: The names of the boxes around it, outermost first, joined by `/`.
        fps:
          type: [number, 'null']
          description: Its frames a second as the file gives them; null when absent (25).
        first_frame:
          type: [integer, 'null']
          description: Its first key frame.
        last_frame:
          type: [integer, 'null']
          description: Its last key frame.
        joints:
          type: array
          items:
            type: string
          description: The joints its unmuted curves move.
        line:
          type: integer
          description: Its line in the file.
    TopicCandidate:
      type: object
      additionalProperties: false
      description: A `sensor_msgs/msg/Imu` topic of a ROS 2 bag.
      required: [index, topic, messages, duration_s, message_encoding]
      properties:
        index:
          type: integer
          minimum: 1
          description: Its place in the order the bag first mentions its topics, which `topic` takes.
        topic:
          type: string
          description: Its name, which `topic` also takes.
        messages:
          type: integer
          minimum: 1
          description: How many messages it holds.
        duration_s:
          type: number
          minimum: 0
          description: From its first message to its last, by their log times.
        message_encoding:
          type: string
          description: How its messages are serialised; only `cdr` is read.
    ExportCandidate:
      type: object
      additionalProperties: false
      description: One export of a Choregraphe Python file.
      required: [index, function, line, joints, duration_s]
      properties:
        index:
          type: integer
          minimum: 1
          description: Its place in file order, what `part` takes.
        function:
          type: [string, 'null']
          description: The function it is in, which `part` also takes.
        line:
          type: integer
          description: The line of its first `names.append`.
        joints:
          type: array
          items:
            type: string
          description: The joints it names.
        duration_s:
          type: number
          description: Its last key time.
