"""The scene store on its own: ids, atomic layout, crash recovery, the LRU cache."""

from __future__ import annotations

import errno
import fcntl
import os

import pytest
from api_support import room_obj

import sensorsim.service.store as store_module
from sensorsim.errors import InvalidInputError, LimitExceededError, NotFoundError, StorageFullError
from sensorsim.service.scene_cache import LruCache
from sensorsim.service.store import SceneStore, check_scene_id


def store_in(path, **kwargs) -> SceneStore:
    return SceneStore(path, **kwargs).open()


def put(store: SceneStore, data: bytes, name: str = "room.obj"):
    upload = store.begin_upload(name)
    upload.write(data)
    return store.commit(upload)


def test_ids_are_strict():
    check_scene_id("0" * 64)
    for bad in ["", "0" * 63, "0" * 65, "../" + "0" * 61, "0" * 63 + "/", "0" * 63 + "G", None, 7]:
        with pytest.raises(InvalidInputError) as raised:
            check_scene_id(bad)
        assert raised.value.field == "scene_id"


def test_layout_is_mesh_plus_sidecar(tmp_path):
    store = store_in(tmp_path)
    record, created = put(store, room_obj())
    assert created
    names = sorted(os.listdir(tmp_path / "scenes"))
    assert names == [f"{record.id}.json", f"{record.id}.obj"]
    assert (tmp_path / "scenes" / f"{record.id}.obj").read_bytes() == room_obj()
    # the id depends on the format as well as the bytes
    other, _ = put(store, room_obj(), "room.bin")  # sniffed as obj: same id
    assert other.id == record.id


def test_upload_limit_removes_the_partial_file(tmp_path):
    store = store_in(tmp_path, max_upload_bytes=100)
    upload = store.begin_upload("room.obj")
    upload.write(b"x" * 60)
    with pytest.raises(LimitExceededError) as raised:
        upload.write(b"x" * 60)
    assert raised.value.field == "file" and raised.value.limit == 100
    assert os.listdir(tmp_path / "scenes") == []


def test_recovery_cleans_what_a_crash_leaves(tmp_path):
    store = store_in(tmp_path)
    kept, _ = put(store, room_obj())
    scenes = tmp_path / "scenes"
    orphan_id = "a" * 64
    (scenes / f"{orphan_id}.obj").write_bytes(room_obj(3.0))  # renamed, sidecar never written
    (scenes / f"{'b' * 64}.json").write_text("{}")  # a sidecar without its mesh
    (scenes / ".tmp-deadbeef.part").write_bytes(b"v 0 0")  # an upload whose writer died
    (scenes / ".tmp-cafe.json").write_bytes(b"{")  # a sidecar being written when it died
    (scenes / "README").write_text("not ours")  # left alone
    live = scenes / ".tmp-live.part"  # an upload in progress in another process: flock held
    fd = os.open(live, os.O_WRONLY | os.O_CREAT)
    fcntl.flock(fd, fcntl.LOCK_EX)
    try:
        reopened = store_in(tmp_path)
        left = sorted(os.listdir(scenes))
        assert left == sorted([f"{kept.id}.json", f"{kept.id}.obj", ".tmp-live.part", "README"])
        assert [r.id for r in reopened.list()] == [kept.id]
    finally:
        os.close(fd)
    store_in(tmp_path)
    assert ".tmp-live.part" not in os.listdir(scenes)  # its writer is gone now


def test_corrupt_or_mismatched_sidecars_are_ignored(tmp_path):
    store = store_in(tmp_path)
    record, _ = put(store, room_obj())
    sidecar = tmp_path / "scenes" / f"{record.id}.json"
    text = sidecar.read_text()
    sidecar.write_text(text[: len(text) // 2])
    assert store.list() == []
    with pytest.raises(NotFoundError):
        store.get(record.id)
    sidecar.write_text(text)
    (tmp_path / "scenes" / f"{record.id}.obj").write_bytes(room_obj() + b"# changed\n")
    assert store.list() == []  # size no longer matches the acknowledged upload


def test_delete_then_scene_is_gone(tmp_path):
    store = store_in(tmp_path)
    record, _ = put(store, room_obj())
    assert store.scene(record.id) is store.scene(record.id)  # cached
    store.delete(record.id)
    assert record.id not in store.cache
    with pytest.raises(NotFoundError):
        store.scene(record.id)


def test_lru_cache_bounds_and_order():
    builds = []
    cache: LruCache[str] = LruCache(2)

    def build(key):
        return lambda: builds.append(key) or key.upper()

    assert cache.get_or_build("a", build("a")) == "A"
    cache.get_or_build("b", build("b"))
    cache.get_or_build("a", build("a"))  # hit, a is now the most recent
    cache.get_or_build("c", build("c"))  # evicts b
    assert len(cache) == 2 and "a" in cache and "c" in cache and "b" not in cache
    assert builds == ["a", "b", "c"] and cache.hits == 1 and cache.misses == 3
    with pytest.raises(ZeroDivisionError):
        cache.get_or_build("d", lambda: 1 / 0)
    assert "d" not in cache
    assert len(LruCache(0)) == 0


def _disk_full(*args, **kwargs):
    raise OSError(errno.ENOSPC, "No space left on device")


def test_a_full_disk_at_the_sidecar_stores_nothing_and_keeps_the_rest(tmp_path, monkeypatch):
    # the mesh is already renamed into place when the sidecar write fails: it must go again
    store = store_in(tmp_path)
    kept, _ = put(store, room_obj())
    before = sorted(os.listdir(tmp_path / "scenes"))
    monkeypatch.setattr(store_module, "_atomic_write", _disk_full)
    with pytest.raises(StorageFullError) as raised:
        put(store, room_obj(size=5.0))
    assert raised.value.field == "file" and "disk is full" in raised.value.message
    monkeypatch.undo()
    assert sorted(os.listdir(tmp_path / "scenes")) == before
    assert [r.id for r in store.list()] == [kept.id]
    assert put(store, room_obj(size=5.0))[1]  # with room again, the same upload is stored


def test_a_full_disk_while_writing_removes_the_partial_upload(tmp_path):
    store = store_in(tmp_path)
    upload = store.begin_upload("room.obj")
    upload.write(b"v 0 0 0\n")
    upload._file = _FullFile(upload._file)
    with pytest.raises(StorageFullError):
        upload.write(b"v 1 0 0\n")
    assert os.listdir(tmp_path / "scenes") == []


class _FullFile:
    """A file whose writes and flushes meet a full disk (its real file still closes)."""

    def __init__(self, real):
        self._real = real
        self.closed = False

    write = flush = staticmethod(_disk_full)

    def fileno(self):
        return self._real.fileno()

    def close(self):
        self.closed = True
        self._real.close()
