"""Run at the start of the sanitizer build's test Python (<build>/sanitizer/python3): the
process keeps the sanitizer runtimes and options it was started with; its children get the
LD_PRELOAD and ASAN_OPTIONS they would have had (the polysmooth command links the runtimes
itself and checks leaks; gdb hangs with them preloaded)."""
import os

for _name in ("LD_PRELOAD", "ASAN_OPTIONS"):
    _saved = os.environ.pop("POLYSMOOTH_SANITIZER_SAVED_" + _name, None)
    if _saved is None:
        continue
    if _saved:
        os.environ[_name] = _saved
    else:
        os.environ.pop(_name, None)
