"""The batch runner (docs/batch.md): a manifest's studies as tasks on Dask (a local cluster of worker
processes, or a running scheduler), or one after another in this process; what is complete from an
earlier run skipped; a task whose worker died run again; the report written whatever happens.
"""

import hashlib
import importlib.util
import json
import os
import shutil
import signal
import time
import uuid

from .. import _core
from . import manifest as manifests
from .outputs import PARTIAL, RECORDS, complete_outputs, read_json, write_json
from .progress import Progress
from .study import record_path, run_task, task_name

RUNS = os.path.join(RECORDS, "runs")  # <out>/.batch/runs/<run>/<task>/: the attempts' marks of one run


def _input_paths(study):
    for key in ("volume", "sequence", "mesh", "segmentation", "reference"):
        value = study.get(key)
        for path in value if isinstance(value, list) else [value]:
            if path:
                yield path


def _fingerprint(study, items):
    """What a task's outputs depend on: the study as resolved, its items and its input files (size and
    modification time; a changed input runs the study again)."""
    inputs = {}
    for path in _input_paths(study):
        info = os.stat(path)
        inputs[path] = [info.st_size, info.st_mtime_ns]
    text = json.dumps({"study": study, "items": items, "inputs": inputs}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()


def _plan(studies, out, run_folder, threads):
    """The tasks: one per study, or one per item of a sequence whose study says "tasks": "items".
    A study whose sequence cannot even be counted fails here and is reported."""
    tasks, failures = [], {}
    for study in studies:
        items_list = [None]
        if study["tasks"] == "items":
            try:
                count = len(study["sequence"]) if isinstance(study["sequence"], list) \
                    else _core.count_volumes(study["sequence"])
            except Exception as error:
                failures[study["id"]] = f"{type(error).__name__}: {error}"
                continue
            items_list = [[i] for i in range(count)]
        for items in items_list:
            name = task_name(study["id"], None if items is None else items[0])
            tasks.append({"study": study, "items": items, "name": name, "out": out, "threads": threads,
                          "attempts": os.path.join(run_folder, name), "fingerprint": _fingerprint(study, items)})
    return tasks, failures


def _complete_record(task):
    """The record of an earlier run of this task when its outputs are all there with their checksums."""
    folder = os.path.join(task["out"], task["study"]["id"])
    try:
        record = read_json(record_path(folder, task["name"]))
    except (OSError, ValueError):
        return None
    if record.get("status") != "complete" or record.get("fingerprint") != task["fingerprint"]:
        return None
    return record if complete_outputs(folder, record) else None


def _attempts(task):
    """[(attempt id, status or None when it did not finish)] from the marks the task's runs left."""
    try:
        names = sorted(os.listdir(task["attempts"]))
    except FileNotFoundError:
        return []
    started = [n[:-len(".started")] for n in names if n.endswith(".started")]
    finished = {}
    for attempt in started:
        try:
            finished[attempt] = read_json(os.path.join(task["attempts"], attempt + ".finished"))["status"]
        except (OSError, ValueError, KeyError):
            finished[attempt] = None
    return [(a, finished[a]) for a in started]


class _DaskExecutor:
    """Tasks on a Dask client: our own retries after a worker's death (the local cluster's scheduler
    gives up on the first one, so that every retry is counted here); ordinary failures are the task's
    record, never retried."""

    def __init__(self, client, scheduler, workers, threads, progress):
        import dask
        import distributed
        self.distributed = distributed
        self.own_cluster = None
        if client is None:
            if scheduler:
                client = distributed.Client(scheduler)
            else:
                # What the nannies put in the environment of every worker process they start (again,
                # after a death): each task's threads for ITK and OpenMP, Dask's messages only when
                # they are errors, and glibc's own malloc settings: Dask's default MALLOC_TRIM_THRESHOLD_
                # of 64 KiB made Track Mesh 1.4 times slower (docs/performance.md). The nanny sets them
                # in this process too; close() puts this process's environment back.
                environ = {name: str(threads) for name in ("ITK_GLOBAL_DEFAULT_NUMBER_OF_THREADS", "OMP_NUM_THREADS",
                                                           "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS")}
                environ["DASK_LOGGING__DISTRIBUTED"] = "error"
                self.environment = {name: os.environ.get(name) for name in environ}
                with dask.config.set({"distributed.scheduler.allowed-failures": 0,
                                      "distributed.nanny.pre-spawn-environ": environ}):
                    self.own_cluster = distributed.LocalCluster(
                        n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=":0",
                        preload=["meshseg.batch.worker"], silence_logs=50)
                client = distributed.Client(self.own_cluster)
            self.own_client = client
        else:
            self.own_client = None
        self.client = client
        if "dashboard" not in client.scheduler_info().get("services", {}):
            progress.message(f"Dask scheduler at {client.scheduler.address} (it serves no dashboard)")
        elif importlib.util.find_spec("bokeh") is None:  # Debian 12 has no bokeh: the info pages only
            progress.message("Dask dashboard (its info pages; the plots need bokeh) at "
                             + client.dashboard_link.replace("/status", "/info/main/workers.html"))
        else:
            progress.message(f"Dask dashboard at {client.dashboard_link}")

    def describe(self):
        info = self.client.scheduler_info()
        return {"scheduler": info.get("address"), "workers": len(info.get("workers", {})),
                "dashboard": self.client.dashboard_link if "dashboard" in info.get("services", {}) else None}

    def run(self, tasks, retries, on_record, on_running):
        submitted = {}  # future -> (task, submissions so far)
        self.pending = set()

        def submit(task, times):
            future = self.client.submit(run_task, task, key=f"meshseg-batch-{task['name']}-{uuid.uuid4().hex[:8]}",
                                        pure=False, retries=0)
            submitted[future] = (task, times)
            self.pending.add(future)
            return future

        slots = max(1, sum(w.get("nthreads", 1) for w in self.client.scheduler_info().get("workers", {}).values()))
        queue = self.distributed.as_completed([submit(t, 1) for t in tasks])
        on_running(min(slots, len(self.pending)))
        for future in queue:
            task, times = submitted.pop(future)
            self.pending.discard(future)
            try:
                record = future.result()
            except self.distributed.scheduler.KilledWorker:
                if times <= retries:
                    queue.add(submit(task, times + 1))
                    continue
                record = {"study": task["study"]["id"], "task": task["name"], "status": "failed", "step": "worker",
                          "error": f"the worker running it died {times} time{'s' if times > 1 else ''} "
                                   f"(--retries {retries})", "seconds": {}}
            except Exception as error:  # e.g. the task could not be unpickled where it ran
                record = {"study": task["study"]["id"], "task": task["name"], "status": "failed", "step": "dask",
                          "error": f"{type(error).__name__}: {error}", "seconds": {}}
            record["submissions"] = times
            on_running(min(slots, len(self.pending)), redraw=False)
            on_record(task, record)

    def cancel(self):
        pending = list(getattr(self, "pending", ()))
        if pending:
            self.client.cancel(pending, force=True)

    def close(self):
        if self.own_client is not None:
            self.own_client.close()
        if self.own_cluster is not None:
            self.own_cluster.close()
            for name, value in self.environment.items():
                if value is None:
                    os.environ.pop(name, None)
                else:
                    os.environ[name] = value


class _SerialExecutor:
    """Tasks one after another in this process (--workers 0): no Dask, the same task function."""

    def describe(self):
        return {"scheduler": None, "workers": 0, "dashboard": None}

    def run(self, tasks, retries, on_record, on_running):
        for task in tasks:
            on_running(1)
            record = run_task(task)
            record["submissions"] = 1
            on_running(0, redraw=False)
            on_record(task, record)

    def cancel(self):
        pass

    def close(self):
        pass


def _task_status(record):
    """'interrupted' (no record: it did not run to its end), 'skipped', 'complete' or 'failed'."""
    if record is None:
        return "interrupted"
    return "skipped" if record.get("skipped") else record["status"]


def _study_status(task_statuses):
    """A study's status from its tasks': failed if one failed, interrupted if one did not finish,
    skipped if all were complete before, else complete."""
    for status in ("failed", "interrupted"):
        if status in task_statuses:
            return status
    return "skipped" if all(s == "skipped" for s in task_statuses) else "complete"


def _study_entry(study, records, tasks, failure):
    """A study's line of the report from its tasks' records."""
    entry = {"id": study["id"], "tasks": [], "outputs": {}, "metrics": {}, "seconds": 0.0, "attempts": 0,
             "retried": []}
    if failure:
        entry.update(status="failed", error=failure)
        return entry
    statuses = []
    for task in tasks:
        record = records.get(task["name"])
        attempts = _attempts(task)
        status = _task_status(record)
        statuses.append(status)
        summary = {"task": task["name"], "status": status, "attempts": len(attempts)}
        if record is not None:
            summary["seconds"] = record.get("seconds", {})
            summary["checks_seconds"] = record.get("checks_seconds", 0.0)
            if record.get("error"):
                summary["error"] = record["error"]
                summary["step"] = record.get("step")
            entry["outputs"].update(record.get("outputs", {}))
            entry["metrics"].update(record.get("metrics", {}))
            if not record.get("skipped"):
                entry["seconds"] += record.get("seconds", {}).get("total", 0.0)
        if len(attempts) > 1 or (record or {}).get("submissions", 1) > 1:
            summary["retried"] = {"attempts": [{"id": a, "finished": s} for a, s in attempts],
                                  "submissions": (record or {}).get("submissions", 1)}
            entry["retried"].append(task["name"])
        entry["attempts"] += len(attempts)
        entry["tasks"].append(summary)
    entry["status"] = _study_status(statuses)
    if entry["status"] == "failed":
        entry["error"] = next(t["error"] for t in entry["tasks"] if t.get("error"))
    return entry


def _markdown(report):
    lines = ["# Batch report", "",
             f"{report['counts']['complete']} complete, {report['counts']['skipped']} skipped (complete before), "
             f"{report['counts']['failed']} failed, {report['counts']['interrupted']} interrupted; "
             f"{report['seconds']:.1f} s on {report['executor']['workers']} workers"
             + (" (interrupted)" if report["interrupted"] else "") + ".", "",
             "| study | status | outputs | Dice | HD95 (mm) | seconds | attempts | note |",
             "|---|---|---|---|---|---|---|---|"]
    for study in report["studies"]:
        dice = [m["dice"] for m in study["metrics"].values() if "dice" in m]
        hd95 = [m["hd95"] for m in study["metrics"].values() if "hd95" in m]
        note = study.get("error", "")
        if study["retried"]:
            note = (note + "; " if note else "") + "retried: " + ", ".join(study["retried"])
        lines.append(f"| {study['id']} | {study['status']} | {len(study['outputs'])} | "
                     + (f"{sum(dice) / len(dice):.3f}" if dice else "") + " | "
                     + (f"{max(hd95):.2f}" if hd95 else "") + f" | {study['seconds']:.1f} | {study['attempts']} | "
                     + note.replace("|", "/").replace("\n", " ") + " |")
    lines += ["", "Outputs and their sha256 checksums are in report.json."]
    return "\n".join(lines) + "\n"


def _remove_partials(out, studies):
    for study in studies:
        shutil.rmtree(os.path.join(out, study["id"], PARTIAL), ignore_errors=True)


def run(manifest, out, client=None, scheduler=None, workers=None, retries=2, threads=None, progress=True):
    """Run a manifest's studies and write out/report.json and out/report.md; return the report (a dict).

    client: a distributed.Client to submit to; scheduler: the address of a running scheduler; neither:
    a local cluster of `workers` processes (default: the cores), or with workers=0 every task in this
    process. retries: how often a task whose worker died runs again. threads: each task's threads for
    tracking and propagation (default: the cores over the workers). Raises ManifestError before any work
    for a manifest that cannot run; KeyboardInterrupt after the report is written when interrupted.
    """
    studies = manifests.load(manifest)
    if isinstance(retries, bool) or not isinstance(retries, int) or retries < 0:
        raise manifests.ManifestError(f"retries: needs a whole number >= 0, not {retries!r}")
    cores = os.cpu_count() or 1
    if workers is None:
        workers = cores
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 0:
        raise manifests.ManifestError(f"workers: needs a whole number >= 0, not {workers!r}")
    local = client is None and not scheduler
    serial = local and workers == 0
    if threads is None:  # the cores shared out on this machine; one each on a cluster's workers
        threads = (cores if serial else max(1, cores // workers)) if local else 1
    if isinstance(threads, bool) or not isinstance(threads, int) or threads < 1:
        raise manifests.ManifestError(f"threads: needs a whole number >= 1, not {threads!r}")
    out = os.path.abspath(os.fspath(out))
    os.makedirs(out, exist_ok=True)
    started = time.time()
    run_id = time.strftime("%Y%m%dT%H%M%S") + "-" + uuid.uuid4().hex[:6]
    run_folder = os.path.join(out, RUNS, run_id)
    tasks, failures = _plan(studies, out, run_folder, threads)

    records = {}
    to_run = []
    for task in tasks:
        record = _complete_record(task)
        if record is not None:
            records[task["name"]] = dict(record, skipped=True)
        else:
            to_run.append(task)

    bar = Progress(len(studies), enabled=progress)
    tasks_of = {}
    for task in tasks:
        tasks_of.setdefault(task["study"]["id"], []).append(task)
    state = {"running": 0}

    def draw():
        counts = {"complete": 0, "failed": len(failures), "skipped": 0, "interrupted": 0}
        for study_tasks in tasks_of.values():  # a study still running counts as "interrupted" here
            counts[_study_status([_task_status(records.get(t["name"])) for t in study_tasks])] += 1
        bar.update(counts["complete"], state["running"], counts["failed"], counts["skipped"])

    def on_record(task, record):
        records[task["name"]] = record
        draw()

    def on_running(count, redraw=True):
        state["running"] = count
        if redraw:
            draw()

    executor = None
    interrupted = False
    timing = {"start_seconds": 0.0, "tasks_seconds": 0.0, "close_seconds": 0.0}  # the executor's
    previous_handler = signal.getsignal(signal.SIGINT)
    try:
        if to_run:
            clock = time.perf_counter()
            executor = _SerialExecutor() if serial else _DaskExecutor(client, scheduler, workers, threads, bar)
            timing["start_seconds"] = time.perf_counter() - clock
        draw()
        if executor is not None:
            clock = time.perf_counter()
            executor.run(to_run, retries, on_record, on_running)
            timing["tasks_seconds"] = time.perf_counter() - clock
    except KeyboardInterrupt:
        interrupted = True
        signal.signal(signal.SIGINT, signal.SIG_IGN)  # a second Ctrl+C must not break the clean-up
        bar.message("interrupted: cancelling the running tasks, writing the report")
        if executor is not None:
            executor.cancel()
    finally:
        description = executor.describe() if executor is not None else {"scheduler": None, "workers": 0,
                                                                         "dashboard": None}
        if executor is not None:
            clock = time.perf_counter()
            executor.close()
            timing["close_seconds"] = time.perf_counter() - clock
        _remove_partials(out, studies)
        bar.close()
        entries = [_study_entry(s, records, tasks_of.get(s["id"], []), failures.get(s["id"])) for s in studies]
        counts = {status: sum(e["status"] == status for e in entries)
                  for status in ("complete", "skipped", "failed", "interrupted")}
        report = {"manifest": os.path.abspath(manifest) if isinstance(manifest, (str, os.PathLike)) else None,
                  "out": out, "run": run_id, "started": started, "seconds": time.time() - started,
                  "interrupted": interrupted, "retries": retries, "threads_per_task": threads,
                  "executor": dict(description, **timing), "counts": counts, "studies": entries}
        write_json(os.path.join(out, "report.json"), report)
        with open(os.path.join(out, "report.md.tmp"), "w", encoding="utf-8") as file:
            file.write(_markdown(report))
        os.replace(os.path.join(out, "report.md.tmp"), os.path.join(out, "report.md"))
        shutil.rmtree(run_folder, ignore_errors=True)
        signal.signal(signal.SIGINT, previous_handler)
    if interrupted:
        raise KeyboardInterrupt
    return report
