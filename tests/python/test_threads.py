"""Two scenarios in two threads: both complete (runs release the GIL). The timing is
printed, not asserted (the machine is shared)."""
import os
import threading
import time

import myospace


def test_two_threads(source_root):
    names = ["reach", "reach_proximal"]
    paths = [os.path.join(source_root, "data", "scenarios", n + ".xml") for n in names]
    scenarios = [myospace.load_scenario(p) for p in paths]
    models = [myospace.scenario_model(s) for s in scenarios]

    serial = []
    for s, m in zip(scenarios, models):
        started = time.perf_counter()
        reference = myospace.Simulation(m, s).run()
        serial.append((time.perf_counter() - started, reference))

    results, errors, seconds = [None, None], [], [0.0, 0.0]

    def work(i):
        try:
            started = time.perf_counter()
            results[i] = myospace.Simulation(models[i], scenarios[i]).run()
            seconds[i] = time.perf_counter() - started
        except Exception as e:  # reported below, with the thread
            errors.append((names[i], e))

    started = time.perf_counter()
    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    wall = time.perf_counter() - started
    assert not errors, errors
    for i in range(2):
        assert results[i].complete and len(results[i]) > 0
        # the same run as alone, value for value
        assert results[i].columns == serial[i][1].columns
        assert (results[i].values == serial[i][1].values).all()
    serial_total = sum(s for s, _ in serial)
    print(f"\nalone: {names[0]} {serial[0][0]:.2f} s, {names[1]} {serial[1][0]:.2f} s (sum {serial_total:.2f} s); "
          f"in two threads: {seconds[0]:.2f} s and {seconds[1]:.2f} s, wall {wall:.2f} s "
          f"({serial_total / wall:.2f}x)")


def test_run_releases_the_gil(source_root):
    """While a run goes on in a thread, Python code in the main thread keeps running."""
    scenario = myospace.load_scenario(os.path.join(source_root, "data", "scenarios", "reach.xml"))
    simulation = myospace.Simulation(myospace.scenario_model(scenario), scenario)
    thread = threading.Thread(target=simulation.run)
    iterations = 0
    thread.start()
    while thread.is_alive():
        iterations += 1
    thread.join()
    print(f"\nmain-thread loop iterations during a {simulation.statistics['wall_seconds']:.2f} s run: {iterations}")
    assert iterations > 1000
