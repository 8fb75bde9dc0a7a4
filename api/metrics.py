"""Prometheus metrics. Job counters live in Redis (the workers finish jobs, not the
API), so they are read at scrape time and are the same on every API replica;
request latency is per API process."""
from __future__ import annotations

import logging

from prometheus_client import CollectorRegistry, Histogram
from prometheus_client.core import CounterMetricFamily, GaugeMetricFamily

from services.queue import JobQueue

log = logging.getLogger("interscene.api")

LATENCY_BUCKETS = (0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0)


class QueueCollector:
    def __init__(self, queue: JobQueue):
        self.queue = queue

    def collect(self):
        try:
            s = self.queue.stats()
        except Exception as exc:  # a scrape must not fail because Redis is down
            log.warning("metrics: redis unavailable: %s", exc)
            up = GaugeMetricFamily("interscene_redis_up", "1 when Redis answered the scrape")
            up.add_metric([], 0)
            yield up
            return
        counters = s["counters"]
        submitted = CounterMetricFamily("interscene_jobs_submitted", "jobs accepted by POST /v1/jobs")
        submitted.add_metric([], counters.get("submitted", 0))
        yield submitted
        finished = CounterMetricFamily("interscene_jobs_finished", "jobs finished, by final status",
                                       labels=["status"])
        for st in ("succeeded", "failed", "canceled"):
            finished.add_metric([st], counters.get(f"finished:{st}", 0))
        yield finished
        g = GaugeMetricFamily("interscene_queue_entries", "entries in the job stream")
        g.add_metric([], s["stream_length"])
        yield g
        g = GaugeMetricFamily("interscene_queue_pending", "entries delivered to a worker, not yet acknowledged")
        g.add_metric([], s["pending"])
        yield g
        up = GaugeMetricFamily("interscene_redis_up", "1 when Redis answered the scrape")
        up.add_metric([], 1)
        yield up


def make_registry(queue: JobQueue) -> tuple[CollectorRegistry, Histogram]:
    registry = CollectorRegistry(auto_describe=False)
    latency = Histogram("interscene_http_request_duration_seconds", "HTTP request latency",
                        ["method", "route", "status"], buckets=LATENCY_BUCKETS, registry=registry)
    registry.register(QueueCollector(queue))
    return registry, latency
