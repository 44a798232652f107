"""Ctrl-C as a test can send it: SIGALRM every 50 ms, raising KeyboardInterrupt (what
Python's SIGINT handler raises) once the scene has reached `frame`, so the interrupt comes
mid-loop however slow the machine is."""
import contextlib
import signal


@contextlib.contextmanager
def interrupt_at(scene, frame):
    def handler(signum, stack):
        if scene.frame >= frame:
            signal.setitimer(signal.ITIMER_REAL, 0)  # once
            raise KeyboardInterrupt

    old = signal.signal(signal.SIGALRM, handler)
    signal.setitimer(signal.ITIMER_REAL, 0.05, 0.05)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
