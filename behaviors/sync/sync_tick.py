"""The per-tick wrapper both sides use: apply received, local work, publish, count."""

from __future__ import annotations

from collections.abc import Callable

from behaviors.sync.scene_replica import SceneReplica
from behaviors.sync.scene_snapshot import SceneSnapshot
from behaviors.sync.tree_replica import TreeReplica
from behaviors.sync.tree_snapshot import TreeSnapshot

LocalWork = Callable[[TreeReplica], None]


class SyncTick:
    """Runs one replica's ticks in the one order that keeps replicas consistent.

    1. apply the snapshots received since the last tick (and the topology they imply),
    2. local work: the executor's tick on the robot, the UI frame on an operator,
    3. publish this replica's snapshot,
    4. advance the update number (done by ``TreeReplica.publish``).

    The behavior scene, when there is one, goes through the same steps beside the tree.

    Args:
        replica: the replica.
        publish: sends a snapshot (the LCM adapter encodes and publishes it).
        scene: the scene replica of the same process, if any.
        publish_scene: sends a scene snapshot.
    """

    def __init__(
        self,
        replica: TreeReplica,
        publish: Callable[[TreeSnapshot], None],
        scene: SceneReplica | None = None,
        publish_scene: Callable[[SceneSnapshot], None] | None = None,
    ) -> None:
        self.replica = replica
        self._publish = publish
        self.scene = scene
        self._publish_scene = publish_scene

    def tick(
        self, agreed_now_s: float, local_now_s: float, local_work: LocalWork | None = None
    ) -> TreeSnapshot:
        """One tick.

        Args:
            agreed_now_s: the time in the agreed frame (robot time) that stamps edits [s].
            local_now_s: this host's clock, for peer liveness [s].
            local_work: what this side does between merging and publishing.
        """
        replica = self.replica
        replica.now_s = agreed_now_s
        replica.apply_received(local_now_s)
        if self.scene is not None:
            self.scene.apply_received(local_now_s)
        if local_work is not None:
            local_work(replica)
        utime = round(agreed_now_s * 1e6)
        snapshot = replica.publish(utime)
        self._publish(snapshot)
        if self.scene is not None and self._publish_scene is not None:
            self._publish_scene(self.scene.publish(utime))
        return snapshot
