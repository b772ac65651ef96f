"""Tests of sdafarm.Client against a running `sda serve`. tests/apps/service_test.sh starts one
in a network namespace of its own and runs this file there with SDA_SERVICE_URL set; without
it, only the test that needs no service runs."""

import os
from pathlib import Path

import pytest

import sdafarm

ROOT = Path(os.environ["SDA_SOURCE_DIR"])
THREE = str(ROOT / "scenes/examples/three_cartons.yaml")
URL = os.environ.get("SDA_SERVICE_URL", "")
needs_service = pytest.mark.skipif(not URL, reason="needs a running sda serve (tests/apps/service_test.sh)")


def test_no_service_is_a_runtime_error_naming_the_bus():
    client = sdafarm.Client("memq://")  # nobody answers on this process's own bus
    with pytest.raises(RuntimeError, match="no reply on SDA_REPLY .* memq://"):
        client.plan(THREE, timeout=0.3)


@needs_service
def test_the_service_names_the_next_removal_and_its_grasp_then_reuses_its_outcomes():
    client = sdafarm.Client(URL)
    # Pulling a lower carton drops what is above it: the top one goes first.
    first = client.plan(THREE, engine="mujoco", policy="sda")
    assert first.status == "planned" and first.next_removal == "top" and first.grasp
    assert [c.object for c in first.choices][0] == "top"
    assert [o for o, _ in first.order] == ["top", "middle", "bottom"]
    assert first.plan_status == "optimal" and first.gap == 0
    assert first.document["reply"] == {"format": "sdafarm-service-reply", "version": 1}
    again = client.plan(THREE, engine="mujoco", policy="sda")
    assert again.simulations == 0 and again.reused >= first.simulations


@needs_service
def test_a_perception_without_the_top_carton_plans_the_two_left():
    client = sdafarm.Client(URL)
    perceived = {"bottom": ((0.6, 0, 0.15), (1, 0, 0, 0)), "middle": ((0.6, 0, 0.45), (1, 0, 0, 0))}
    reply = client.plan(THREE, perceived=perceived, engine="mujoco")
    assert [c.object for c in reply.choices] == ["middle", "bottom"]


@needs_service
def test_a_refused_request_raises_service_error_with_the_reply():
    client = sdafarm.Client(URL)
    with pytest.raises(sdafarm.ServiceError, match="cleverest") as caught:
        client.plan(THREE, policy="cleverest")
    assert caught.value.reply["status"] == "error"
    with pytest.raises(sdafarm.ServiceError, match="'lid' is not an object"):
        client.plan(THREE, perceived={"lid": ((0, 0, 0), (1, 0, 0, 0))})
