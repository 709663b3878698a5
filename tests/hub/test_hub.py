"""A real JupyterHub with hub/jupyterhub_config.py: three students at once.

JupyterHub, configurable-http-proxy (npm) and three single-user servers on 127.0.0.1 only.  The
test loads the one-server recipe unchanged and swaps in what a test needs:

* jupyterhub's DummyAuthenticator (one shared password), for this test only;
* ``SimpleLocalProcessSpawner``: jupyterhub's LocalProcessSpawner that runs each server as the
  current user in its own home folder (``homes/<student>``), instead of a system user per
  student.  Chosen over ``useradd``: it needs no root, leaves no account behind when the test
  is killed, and the recipe's LocalProcessSpawner settings (environment, arguments, limits,
  culler) apply unchanged; what it skips, the uid switch, is the operating system's part;
* short culling times (the recipe's environment variables).

Each student logs in through the REST API (a token from username and password), starts a server,
gets the lab in their home (a copy of this checkout, as the nbgitpuller link gives), and runs
notebook 00 and notebook 04 at the same time through their server's kernel API (REST + the
kernel websocket).  Then: every cell ran, each student's files are in their own root and no one
else's server lets them in, and the idle culler stops the servers once they are idle.

Bounded: every wait has a deadline, the polls sleep, nothing leaves 127.0.0.1.
"""
from __future__ import annotations

import asyncio
import json
import os
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import time
import uuid
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
HUB_CONFIG = REPO / "hub" / "jupyterhub_config.py"
STUDENTS = ("ada", "grace", "alan")
NOTEBOOKS = ("00_start_here.ipynb", "04_normals_and_interpolation.ipynb")
LAB_DIR = "tp-shaders"
COPIED = ("tplib", "shaders", "notebooks", "jupyter_config", "teacher")
CULL_TIMEOUT, CULL_EVERY = 60, 10
CELL_TIMEOUT = 300
HUB_START_TIMEOUT = 60
SPAWN_TIMEOUT = 180
CULL_WAIT = CULL_TIMEOUT + 6 * CULL_EVERY + 60

pytestmark = pytest.mark.full


def _missing() -> str | None:
    if shutil.which("configurable-http-proxy") is None:
        return ("JupyterHub's proxy is missing: npm install -g configurable-http-proxy "
                "(needs Node.js)")
    for module, package in (("jupyterhub", "jupyterhub"),
                            ("jupyterhub_idle_culler", "jupyterhub-idle-culler")):
        try:
            __import__(module)
        except ImportError:
            return f"{package} is missing: pip install -e '.[hub]'"
    return None


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


TEST_CONFIG = """\
import sys
c = get_config()
load_subconfig({recipe!r})
c.JupyterHub.bind_url = "http://127.0.0.1:{port}"
c.JupyterHub.hub_ip = "127.0.0.1"
c.JupyterHub.hub_port = {hub_port}
c.ConfigurableHTTPProxy.api_url = "http://127.0.0.1:{api_port}"
c.JupyterHub.authenticator_class = "dummy"
c.DummyAuthenticator.password = {password!r}
c.Authenticator.allowed_users = set({students!r})
c.JupyterHub.spawner_class = "simple"
c.SimpleLocalProcessSpawner.home_dir_template = {homes!r} + "/{{username}}"
c.Spawner.ip = "127.0.0.1"
c.Spawner.cmd = [sys.executable, "-m", "jupyterhub.singleuser"]
if {root!r}:
    c.Spawner.args.append("--ServerApp.allow_root=True")
# activity reaches the hub every 5 s, so that the short culling time sees busy servers busy
c.JupyterHub.last_activity_interval = 5
c.Spawner.environment["JUPYTERHUB_ACTIVITY_INTERVAL"] = "5"
c.JupyterHub.services.append({{"name": "test-driver", "api_token": {admin!r}}})
c.JupyterHub.load_roles.append({{"name": "test-driver", "services": ["test-driver"],
                                 "scopes": ["list:users", "read:users", "read:servers"]}})
"""


class Hub:
    """The hub process, its URLs and a small REST client (tornado, as JupyterHub uses)."""

    def __init__(self, root: Path):
        self.root, self.homes = root, root / "homes"
        self.port, self.password, self.admin = _free_port(), secrets.token_hex(8), secrets.token_hex(16)
        self.url = f"http://127.0.0.1:{self.port}"
        self.homes.mkdir()
        config = root / "test_config.py"
        config.write_text(TEST_CONFIG.format(
            recipe=str(HUB_CONFIG), port=self.port, hub_port=_free_port(), api_port=_free_port(),
            password=self.password, students=STUDENTS, homes=str(self.homes),
            root=os.geteuid() == 0, admin=self.admin))
        env = dict(os.environ, TPLIB_HUB_SPAWNER="local", TPLIB_HUB_CULL_TIMEOUT=str(CULL_TIMEOUT),
                   TPLIB_HUB_CULL_EVERY=str(CULL_EVERY), CONFIGPROXY_AUTH_TOKEN=secrets.token_hex(16),
                   TPLIB_HUB_COOKIE_SECRET=str(root / "cookie_secret"),
                   TPLIB_HUB_DB=f"sqlite:///{root / 'hub.sqlite'}")
        env.pop("PYTHONPATH", None)  # the recipe puts each student's own copy first
        self.log = open(root / "hub.log", "w")
        self.process = subprocess.Popen([sys.executable, "-m", "jupyterhub", "-f", str(config)],
                                        cwd=root, env=env, stdout=self.log, stderr=subprocess.STDOUT,
                                        start_new_session=True)

    async def request(self, method, url, token=None, body=None, ok=(200, 201, 202, 204)):
        from tornado.httpclient import AsyncHTTPClient, HTTPClientError

        headers = {"Authorization": f"token {token}"} if token else {}
        data = None if body is None else json.dumps(body)
        if data is None and method in ("POST", "PUT"):
            data = ""
        try:
            answer = await AsyncHTTPClient().fetch(self.url + url, method=method, headers=headers,
                                                   body=data, request_timeout=60,
                                                   follow_redirects=False)
        except HTTPClientError as error:
            if error.code in ok:
                return error.code, None
            raise AssertionError(f"{method} {url}: {error.code} {error.response.body[:300] if error.response else ''}")
        assert answer.code in ok, f"{method} {url}: {answer.code}"
        return answer.code, json.loads(answer.body) if answer.body else None

    async def wait_ready(self):
        deadline = time.monotonic() + HUB_START_TIMEOUT
        while True:
            try:
                await self.request("GET", "/hub/api/")
                return
            except (OSError, AssertionError):
                if time.monotonic() > deadline or self.process.poll() is not None:
                    raise AssertionError("the hub did not start:\n" + self.tail())
                await asyncio.sleep(0.5)

    def tail(self, lines=40) -> str:
        self.log.flush()
        return "\n".join((self.root / "hub.log").read_text().splitlines()[-lines:])

    def stop(self):
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
            try:
                self.process.wait(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(self.process.pid, signal.SIGKILL)
                self.process.wait(timeout=10)
        self.log.close()
        for pid in _servers_under(self.homes):  # a server the hub did not stop
            os.kill(pid, signal.SIGKILL)


def _servers_under(homes: Path) -> list[int]:
    """Pids of processes whose working folder is inside ``homes`` (servers and kernels)."""
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                cwd = Path(os.readlink(entry / "cwd"))
            except OSError:
                continue
            if cwd == homes or homes in cwd.parents:
                found.append(int(entry.name))
    return found


def _give_lab(home: Path) -> None:
    """What the nbgitpuller link of hub/README.md does: the lab in the student's home."""
    lab = home / LAB_DIR
    for name in COPIED:
        shutil.copytree(REPO / name, lab / name,
                        ignore=shutil.ignore_patterns("__pycache__", ".ipynb_checkpoints"))


async def _run_notebook(hub: Hub, student: str, token: str, notebook: str) -> dict:
    """Every code cell of ``notebook`` through the student's kernel API, then one cell that
    reports where the kernel runs; returns the replies and that report."""
    import nbformat
    from tornado.httpclient import HTTPRequest
    from tornado.websocket import websocket_connect

    path = f"{LAB_DIR}/notebooks/{notebook}"
    cells = [c.source for c in nbformat.read(hub.homes / student / path, 4).cells
             if c.cell_type == "code"]
    report = ("import json, os, pathlib; pathlib.Path('ran-{nb}.txt').write_text(os.environ['JUPYTERHUB_USER']); "
              "print(json.dumps({{'cwd': os.getcwd(), 'user': os.environ['JUPYTERHUB_USER'], "
              "'lp': os.environ.get('LP_NUM_THREADS')}}))").format(nb=notebook[:2])
    _, session = await hub.request("POST", f"/user/{student}/api/sessions", token,
                                   {"path": path, "type": "notebook", "name": notebook,
                                    "kernel": {"name": "python3"}})
    kernel = session["kernel"]["id"]
    ws_url = hub.url.replace("http", "ws") + f"/user/{student}/api/kernels/{kernel}/channels"
    # three kernels start at once on two cores: the kernel's channels open once it answers,
    # which takes longer than tornado's 20 s default under that load (bounded all the same)
    ws = await websocket_connect(HTTPRequest(ws_url, headers={"Authorization": f"token {token}"},
                                             connect_timeout=180, request_timeout=180),
                                 max_message_size=64 * 1024 * 1024)
    session_id, replies, printed = uuid.uuid4().hex, [], []
    try:
        for source in [*cells, report]:
            msg_id = uuid.uuid4().hex
            ws.write_message(json.dumps({
                "header": {"msg_id": msg_id, "msg_type": "execute_request", "session": session_id,
                           "username": student, "version": "5.3", "date": ""},
                "parent_header": {}, "metadata": {}, "channel": "shell", "buffers": [],
                "content": {"code": source, "silent": False, "store_history": True,
                            "user_expressions": {}, "allow_stdin": False, "stop_on_error": True}}))
            deadline = time.monotonic() + CELL_TIMEOUT
            reply, idle = None, False
            while reply is None or not idle:  # the reply (shell) and the end of outputs (iopub)
                left = deadline - time.monotonic()
                assert left > 0, f"{student} {notebook}: a cell ran past {CELL_TIMEOUT} s"
                raw = await asyncio.wait_for(ws.read_message(), left)
                assert raw is not None, f"{student} {notebook}: the kernel websocket closed"
                if isinstance(raw, bytes):  # a message with binary buffers (widgets): not ours
                    continue
                msg = json.loads(raw)
                if msg.get("parent_header", {}).get("msg_id") != msg_id:
                    continue
                if msg["msg_type"] == "stream" and source is report:
                    printed.append(msg["content"]["text"])
                if msg["msg_type"] == "execute_reply":
                    reply = msg["content"]
                idle = idle or (msg["msg_type"] == "status"
                                and msg["content"]["execution_state"] == "idle")
            replies.append(reply)
            if replies[-1]["status"] != "ok" and source is not report:
                break
    finally:
        ws.close()
    return {"cells": len(cells), "replies": replies,
            "report": json.loads("".join(printed)) if printed else None}


async def _class(hub: Hub) -> None:
    await hub.wait_ready()
    # log in: a token from each student's username and password, through the REST API
    tokens = {}
    for student in STUDENTS:
        _, answer = await hub.request("POST", f"/hub/api/users/{student}/tokens", body={
            "auth": {"username": student, "password": hub.password}, "note": "test_hub",
            "expires_in": 900})
        tokens[student] = answer["token"]
        _give_lab(hub.homes / student)
    # start the three servers at once
    await asyncio.gather(*(hub.request("POST", f"/hub/api/users/{s}/server", tokens[s])
                           for s in STUDENTS))
    deadline = time.monotonic() + SPAWN_TIMEOUT
    for student in STUDENTS:
        while True:
            _, user = await hub.request("GET", f"/hub/api/users/{student}", tokens[student])
            if user["servers"].get("", {}).get("ready"):
                break
            assert time.monotonic() < deadline, f"{student}'s server did not start:\n" + hub.tail()
            await asyncio.sleep(1.0)

    # notebook 00 and notebook 04 in each, all six at the same time
    jobs = [(s, nb) for s in STUDENTS for nb in NOTEBOOKS]
    results = await asyncio.gather(*(_run_notebook(hub, s, tokens[s], nb) for s, nb in jobs))
    for (student, notebook), result in zip(jobs, results):
        failed = [r for r in result["replies"] if r["status"] != "ok"]
        assert not failed, f"{student} {notebook}: {failed[0].get('ename')}: {failed[0].get('evalue')}"
        assert len(result["replies"]) == result["cells"] + 1, (student, notebook)
        counts = [r["execution_count"] for r in result["replies"]]
        assert counts == list(range(1, result["cells"] + 2)), (student, notebook, counts)
        report = result["report"]
        home = hub.homes / student
        assert report["user"] == student
        assert Path(report["cwd"]) == home / LAB_DIR / "notebooks", report
        assert report["lp"] == "2", "the recipe's LP_NUM_THREADS did not reach the kernel"
        assert (home / LAB_DIR / "notebooks" / f"ran-{notebook[:2]}.txt").read_text() == student

    # each student's files are their own: their server's root is their home, and no other
    # student's server lets them in
    for student in STUDENTS:
        await hub.request("PUT", f"/user/{student}/api/contents/mine.txt", tokens[student],
                          {"type": "file", "format": "text", "content": student})
        assert (hub.homes / student / "mine.txt").read_text() == student
        _, listing = await hub.request("GET", f"/user/{student}/api/contents/", tokens[student])
        assert {item["name"] for item in listing["content"]} == {LAB_DIR, "mine.txt"}
        for other in STUDENTS:
            if other != student:
                code, _ = await hub.request("GET", f"/user/{other}/api/contents/mine.txt",
                                            tokens[student], ok=(302, 403, 404))
                assert code in (302, 403, 404), f"{student} reached {other}'s files"

    # now every server is idle: the culler stops them
    deadline = time.monotonic() + CULL_WAIT
    waiting = set(STUDENTS)
    while waiting:
        for student in sorted(waiting):
            _, user = await hub.request("GET", f"/hub/api/users/{student}", hub.admin)
            if not user["servers"]:
                waiting.discard(student)
        assert time.monotonic() < deadline or not waiting, (
            f"the idle culler left {sorted(waiting)}'s servers running after {CULL_WAIT} s:\n"
            + hub.tail())
        await asyncio.sleep(2.0)
    log = (hub.root / "hub.log").read_text()
    for student in STUDENTS:  # stopped by the culler (not by a failed server)
        assert f"Culling server {student} " in log, f"{student}'s server stopped, not culled"
    # and with their servers, their kernels: no process is left in any student's home
    deadline = time.monotonic() + 30
    while _servers_under(hub.homes):
        assert time.monotonic() < deadline, f"processes left in homes: {_servers_under(hub.homes)}"
        await asyncio.sleep(1.0)


def test_three_students_on_the_recipe_hub(tmp_path):
    missing = _missing()
    if missing:
        pytest.skip(missing)
    hub = Hub(tmp_path)
    try:
        asyncio.run(_class(hub))
    finally:
        hub.stop()
