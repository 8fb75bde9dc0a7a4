"""The S3 result storage against moto's server mode: a real S3 HTTP endpoint on
loopback, started here. The Storage interface itself, then a worker storing its
results there and the API serving them (streamed, or as a presigned-URL redirect)."""
from __future__ import annotations

import httpx
import pytest

from conftest import free_port
from pipeline_stack import hold_models, job_body, start_stack  # noqa: F401

pytest.importorskip("boto3")
moto_server = pytest.importorskip("moto.server")

BUCKET = "interscene-test"
CREDS = {"AWS_ACCESS_KEY_ID": "testing", "AWS_SECRET_ACCESS_KEY": "testing", "AWS_DEFAULT_REGION": "us-east-1"}


@pytest.fixture(scope="module")
def s3_endpoint():
    mp = pytest.MonkeyPatch()
    for k, v in CREDS.items():
        mp.setenv(k, v)
    mp.delenv("AWS_PROFILE", raising=False)
    port = free_port()
    server = moto_server.ThreadedMotoServer(ip_address="127.0.0.1", port=port, verbose=False)
    server.start()
    url = f"http://127.0.0.1:{port}"
    try:
        import boto3

        boto3.client("s3", endpoint_url=url, region_name="us-east-1").create_bucket(Bucket=BUCKET)
        yield url
    finally:
        server.stop()
        mp.undo()


def storage(endpoint, **kw):
    from services.storage import S3Storage

    return S3Storage(BUCKET, kw.pop("prefix", "unit/"), endpoint_url=endpoint, region="us-east-1", **kw)


def test_s3_storage_interface(s3_endpoint):
    from services.storage import ObjectNotFound, StorageError

    st = storage(s3_endpoint, presign=True, presign_ttl_s=60)
    job = "0123456789abcdef01234567"
    st.put(job, "1-aa/clip.npz", b"\x00npz bytes")
    st.put(job, "1-aa/clip.json", b"{}")
    st.put(job, "2-bb/clip.npz", b"other")
    assert st.get(job, "1-aa/clip.npz") == b"\x00npz bytes"
    assert st.exists(job, "1-aa/clip.json") and not st.exists(job, "9-zz/clip.json")
    assert st.list(job) == ["1-aa/clip.json", "1-aa/clip.npz", "2-bb/clip.npz"]
    assert dict(st.iter_jobs()).keys() == {job}
    assert st.path(job, "1-aa/clip.npz") is None
    url = st.url(job, "1-aa/clip.npz")
    assert url and httpx.get(url).content == b"\x00npz bytes"  # presigned: no credentials needed
    st.delete(job, "2-bb/clip.npz")
    assert st.list(job) == ["1-aa/clip.json", "1-aa/clip.npz"]
    with pytest.raises(ObjectNotFound):
        st.get(job, "2-bb/clip.npz")
    for bad_job, bad_name in (("../x", "a"), (job, "../../etc/passwd"), (job, "a//b"), (job, "")):
        with pytest.raises(StorageError):
            st.put(bad_job, bad_name, b"x")
    st.delete(job)
    assert st.list(job) == [] and list(st.iter_jobs()) == []
    assert storage(s3_endpoint).url(job, "1-aa/clip.npz") is None  # presigning off
    # shared artefacts (a mesh's hulls by content hash): beside the jobs, never one of them
    assert st.get_shared("hulls/abc.npz") is None
    st.put_shared("hulls/abc.npz", b"hull bytes")
    assert storage(s3_endpoint).get_shared("hulls/abc.npz") == b"hull bytes"  # another client, same bucket
    assert list(st.iter_jobs()) == []
    with pytest.raises(StorageError):
        st.put_shared("../escape", b"x")


def test_worker_and_api_on_s3(s3_endpoint, redis_url, tmp_path_factory, hold_models):  # noqa: F811
    """A worker (in this process, the real pipeline) stores its results in the bucket
    named by the environment; the API streams them, or redirects to a presigned URL."""
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        from fastapi.testclient import TestClient

    from api.app import create_app
    from services.config import get_settings
    from services.storage import S3Storage, get_storage
    from worker.main import Worker

    env = {"INTERSCENE_S3_BUCKET": BUCKET, "INTERSCENE_S3_PREFIX": "results", "INTERSCENE_S3_ENDPOINT_URL": s3_endpoint,
           "INTERSCENE_S3_REGION": "us-east-1"}
    tmp = tmp_path_factory.mktemp("s3-stack")
    with start_stack(redis_url, tmp, hold_models, env=env, workers=0, serve=False):
        assert isinstance(get_storage(), S3Storage)
        with TestClient(create_app(), follow_redirects=False) as c:
            job_id = c.post("/v1/jobs", json=job_body()).json()["id"]
            w = Worker(name="s3-worker")
            try:
                d = w.queue.fetch("s3-worker", 1000)
                assert d is not None and d.job_id == job_id
                assert w.process(d) == "succeeded"
            finally:
                w.queue.close()
            assert c.get(f"/v1/jobs/{job_id}").json()["status"] == "succeeded"
            st = get_storage()
            names = st.list(job_id)
            assert sorted(n.split("/")[1] for n in names) == ["clip.json", "clip.npz", "scene.json"]
            assert not (tmp / "results").exists()  # nothing on the local disk
            stored = st.get(job_id, next(n for n in names if n.endswith(".npz")))
            r = c.get(f"/v1/jobs/{job_id}/clip", params={"format": "npz"})  # streamed by the API
            assert r.status_code == 200 and r.content == stored
        presign = get_settings().with_overrides(s3_presign=True, s3_presign_ttl_s=120)
        with TestClient(create_app(presign), follow_redirects=False) as c:
            r = c.get(f"/v1/jobs/{job_id}/clip", params={"format": "npz"})
            assert r.status_code == 307 and r.headers["location"].startswith(s3_endpoint)
            assert httpx.get(r.headers["location"]).content == stored  # what Client.download follows
