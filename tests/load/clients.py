"""The service's load test with clients written in Python (issue 20), as a design tool or a
notebook would call the API: `--clients` threads each posting a small sweep and reading back its
job, cases and polar, for `--seconds`, beside `--streams` threads following the event stream of
a long sweep (`--job`) to its end.

Run by `cargo bench -p dpcap-tests --bench service -- load-python`, which starts the server, the
long sweep and this script on the same cores, and prints its figures from the JSON this prints:
every latency of `GET /api/v1/jobs/{id}` (ms), the errors (any other answer than 202 to a post
or 200 to a read, a refused connection, a stream that did not end with `event: end`), how many
streams ended and how many cases of the long sweep were done when the clients stopped.

Each client is its own process (`--processes`, threads within): in one interpreter the 50
clients would wait for each other's global interpreter lock, and that wait would be timed as
the server's latency.
"""

import argparse
import json
import multiprocessing
import threading
import time

import requests


def client(api, index, start, until, out):
    time.sleep(max(0.0, start - time.time()))
    session = requests.Session()
    latencies, errors, n = [], 0, 0
    while time.time() < until:
        n += 1
        job = {
            "kind": "sweep",
            "vessel": "tug-model",
            "speeds_kn": [6 + index % 5],
            "directions_deg": [n % 36 * 10],
            "duration_s": 10,
        }
        try:
            accepted = session.post(f"{api}jobs", json=job, timeout=30)
            if accepted.status_code != 202:
                errors += 1
                continue
            job_id = accepted.json()["id"]
            for path in (f"jobs/{job_id}", f"jobs/{job_id}/cases", f"jobs/{job_id}/polar"):
                started = time.perf_counter()
                answer = session.get(f"{api}{path}", timeout=30)
                elapsed = (time.perf_counter() - started) * 1e3
                if path == f"jobs/{job_id}":
                    latencies.append(elapsed)
                if answer.status_code != 200:
                    errors += 1
        except requests.RequestException:
            errors += 1
    out.put((latencies, errors))


def clients_process(api, indices, start, until, out):
    threads = [
        threading.Thread(target=client, args=(api, i, start, until, out)) for i in indices
    ]
    for t in threads:
        t.start()
    for t in threads:
        t.join()


def stream(url, ended, errors, lock):
    try:
        with requests.get(url, stream=True, timeout=600) as response:
            if response.status_code != 200:
                raise requests.RequestException(f"status {response.status_code}")
            text = b""
            for chunk in response.iter_content(chunk_size=None):
                text += chunk
            done = b"event: end" in text
    except requests.RequestException:
        done = False
    with lock:
        if done:
            ended[0] += 1
        else:
            errors[0] += 1


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--api", required=True, help="the API's base, ending in /api/v1/")
    parser.add_argument("--job", type=int, required=True, help="the long sweep to follow")
    parser.add_argument("--clients", type=int, default=50)
    parser.add_argument("--processes", type=int, default=50)
    parser.add_argument("--streams", type=int, default=200)
    parser.add_argument("--seconds", type=float, default=20.0)
    args = parser.parse_args()

    # the client processes fork before this one starts any thread; they begin once the streams
    # are open
    start = time.time() + 2.0
    until = start + args.seconds
    out = multiprocessing.Queue()
    groups = [list(range(args.clients))[p :: args.processes] for p in range(args.processes)]
    processes = [
        multiprocessing.Process(target=clients_process, args=(args.api, g, start, until, out))
        for g in groups
        if g
    ]
    for p in processes:
        p.start()

    ended, stream_errors, lock = [0], [0], threading.Lock()
    url = f"{args.api}jobs/{args.job}/events"
    streams = [
        threading.Thread(target=stream, args=(url, ended, stream_errors, lock))
        for _ in range(args.streams)
    ]
    for t in streams:
        t.start()

    latencies, errors = [], 0
    for _ in range(args.clients):
        got, failed = out.get()
        latencies += got
        errors += failed
    for p in processes:
        p.join()
    sweep_done = requests.get(f"{args.api}jobs/{args.job}", timeout=30).json()["progress"]["done"]
    for t in streams:
        t.join()

    print(
        json.dumps(
            {
                "latencies_ms": latencies,
                "errors": errors + stream_errors[0],
                "streams_ended": ended[0],
                "sweep_done": sweep_done,
            }
        )
    )


if __name__ == "__main__":
    main()
