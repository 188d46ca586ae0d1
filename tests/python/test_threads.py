"""Long work runs with the GIL released: another Python thread keeps running meanwhile."""
import threading
import time

import granet
from conftest import EXAMPLE


def test_other_threads_run_while_granet_computes():
    done, ticks = threading.Event(), []
    timing = {}

    def work():
        start = time.perf_counter()
        granet.moduli(EXAMPLE, solver="iterative")  # 500 grains: about a second
        timing["call"] = time.perf_counter() - start
        done.set()

    worker = threading.Thread(target=work)
    worker.start()
    while not done.is_set():
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    worker.join()
    gaps = [b - a for a, b in zip(ticks, ticks[1:])]
    # With the GIL held for the call this thread would stand still for all of it.
    assert timing["call"] > 0.1
    assert max(gaps) < 0.5 * timing["call"], (max(gaps), timing["call"])
