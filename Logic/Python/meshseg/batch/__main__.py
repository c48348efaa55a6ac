"""`meshseg batch MANIFEST.json --out DIR [--scheduler ADDRESS] [--workers N] [--retries K]`."""

import argparse
import sys

from .manifest import ManifestError
from .runner import run


def main(argv=None):
    parser = argparse.ArgumentParser(prog="meshseg batch", description="Recorded work over many studies on Dask.")
    parser.add_argument("manifest", help="the manifest (JSON; docs/batch.md)")
    parser.add_argument("--out", required=True, help="the output folder (report.json, report.md, one folder per study)")
    parser.add_argument("--scheduler", help="the address of a running Dask scheduler (default: a local cluster)")
    parser.add_argument("--workers", type=int, help="worker processes of the local cluster (default: the cores; "
                        "0: every task in this process)")
    parser.add_argument("--retries", type=int, default=2, help="runs again of a task whose worker died (2)")
    parser.add_argument("--threads", type=int, help="threads of each task's tracking and propagation")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    args = parser.parse_args(argv)
    try:
        report = run(args.manifest, args.out, scheduler=args.scheduler, workers=args.workers, retries=args.retries,
                     threads=args.threads, progress=not args.quiet)
    except ManifestError as error:
        print(f"meshseg: error: {error}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"meshseg: interrupted; the report is in {args.out}/report.md", file=sys.stderr)
        return 130
    counts = report["counts"]
    print(f"{counts['complete']} complete, {counts['skipped']} skipped, {counts['failed']} failed; "
          f"report: {args.out}/report.md")
    for study in report["studies"]:
        if study["status"] == "failed":
            print(f"meshseg: study '{study['id']}' failed: {study['error']}", file=sys.stderr)
    return 1 if counts["failed"] else 0


if __name__ == "__main__":
    sys.exit(main())
