"""The kitchen scene: DIRECT client, containers that hold their spheres, sleeping bodies that wake, frames."""

from __future__ import annotations

import imageio.v3 as iio
import numpy as np
import pybullet as pb
import pytest

from foonql.sim.bodies import inner_radius
from foonql.sim.frames import FrameRecorder
from foonql.sim.outcomes import to_local
from foonql.sim.scene import KitchenScene

pytestmark = pytest.mark.sim


def test_scene_owns_one_direct_client_and_closes_it():
    with KitchenScene() as scene:
        client = scene.client
        assert pb.getConnectionInfo(physicsClientId=client)["connectionMethod"] == pb.DIRECT
        assert len(scene.arm.joint_limits) == 7
    assert not pb.isConnected(physicsClientId=client)


@pytest.mark.parametrize("container, contents", [("pitcher", "water"), ("jar", "salt"), ("bowl", "rice")])
def test_spheres_settle_inside_their_container(container, contents):
    with KitchenScene() as scene:
        holder = scene.add_object(container, (0.5, 0.0))
        group = scene.add_contents(contents, holder.name)
        scene.settle(1.0)
        local = to_local(scene.pose(holder.name), scene.sphere_positions(group.name))
        assert len(local) == group.spec.count
        assert np.all(np.hypot(local[:, 0], local[:, 1]) <= inner_radius(holder.spec))
        assert np.all((local[:, 2] > 0) & (local[:, 2] < holder.spec.height))


def test_a_sleeping_body_wakes_and_moves_when_something_hits_it():
    with KitchenScene() as scene:
        cup = scene.add_object("cup", (0.5, 0.2))
        scene.settle(0.3)
        scene.keep_awake(set())  # the cup is not in the step: it sleeps
        start = scene.pose(cup.name).position
        shape = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[0.03] * 3, physicsClientId=scene.client)
        box = pb.createMultiBody(1.0, shape, -1, [0.5, 0.0, 0.05], physicsClientId=scene.client)
        pb.resetBaseVelocity(box, [0, 3, 0], physicsClientId=scene.client)
        scene.settle(1.0)
        assert scene.pose(cup.name).position[1] - start[1] > 0.05


def test_frames_are_png_files_from_the_software_renderer(tmp_path):
    with KitchenScene() as scene:
        scene.add_object("bowl", (0.5, 0.0))
        recorder = FrameRecorder(tmp_path, every=0.1, size=(64, 48))
        scene.observers.append(recorder)
        scene.settle(0.25)
    assert len(recorder.written) == 3
    data = recorder.written[0].read_bytes()
    assert data.startswith(b"\x89PNG\r\n\x1a\n") and b"IHDR" in data[:16]
    gif = recorder.end_step(1)
    assert gif.name == "step_01.gif" and gif.read_bytes().startswith(b"GIF8")
    assert iio.imread(gif).shape[1:] == (48, 64, 3)  # (pillow merges the identical frames of a still scene)
    assert recorder.end_step(2) is None  # no frames since
