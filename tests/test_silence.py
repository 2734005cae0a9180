"""Silencing C output is process-wide: threads that silence at once must leave stdout working."""

import subprocess
import sys
import textwrap

INTERLEAVED = textwrap.dedent("""
    import os, threading
    from quadlib.worlds._silence import silenced

    a_in, b_in, a_out = threading.Event(), threading.Event(), threading.Event()

    def first():
        with silenced():
            a_in.set()
            b_in.wait()
        a_out.set()

    def second():
        a_in.wait()
        with silenced():
            b_in.set()
            a_out.wait()  # the first thread leaves while this one is still inside
            os.write(1, b"hidden\\n")

    threads = [threading.Thread(target=first), threading.Thread(target=second)]
    [t.start() for t in threads]
    [t.join() for t in threads]
    os.write(1, b"stdout works\\n")
""")

CONCURRENT_BUILDS = textwrap.dedent("""
    import os
    from concurrent.futures import ThreadPoolExecutor
    from quadlib.worlds.world3d import World3D

    def build(_):
        with World3D() as world:
            return world.body is not None

    with ThreadPoolExecutor(4) as pool:
        assert all(pool.map(build, range(8)))
    os.write(1, b"stdout works\\n")
    os.write(2, b"stderr works\\n")
""")


def _run(code):
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)


def test_stdout_works_after_two_threads_silence_in_overlapping_blocks():
    done = _run(INTERLEAVED)
    assert done.returncode == 0, done.stderr
    assert done.stdout == "stdout works\n"


def test_stdout_and_stderr_work_after_worlds_are_built_from_several_threads():
    done = _run(CONCURRENT_BUILDS)
    assert done.returncode == 0, done.stderr
    assert "stdout works" in done.stdout
    assert "stderr works" in done.stderr
