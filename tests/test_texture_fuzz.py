"""The texture sampler under AddressSanitizer and UBSan: tests/test_texture_fuzz.c runs
thousands of random, inconsistent descriptors and hostile coordinates through the VM's
texture instructions; any read outside a level's bytes or any undefined behaviour
fails the run.  Skipped (saying why) where no C compiler with the sanitizers exists."""
import os
import shutil
import subprocess

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
CSRC = os.path.join(os.path.dirname(HERE), "csrc")


def test_texture_ops_stay_inside_their_buffers(tmp_path):
    cc = shutil.which("gcc") or shutil.which("cc")
    if cc is None:
        pytest.skip("no C compiler")
    exe = tmp_path / "fuzz"
    cmd = [cc, "-std=c11", "-O1", "-g", "-fsanitize=address,undefined",
           "-fno-sanitize-recover=all", "-ffp-contract=off", "-I", CSRC,
           os.path.join(HERE, "test_texture_fuzz.c"), os.path.join(CSRC, "pgl_texture.c"),
           os.path.join(CSRC, "pgl_texture_fast.c"), os.path.join(CSRC, "pgl_vm.c"), "-lm",
           "-o", str(exe)]
    build = subprocess.run(cmd, capture_output=True, text=True)
    if build.returncode != 0:
        if "sanitize" in build.stderr or "asan" in build.stderr.lower():
            pytest.skip(f"the compiler has no sanitizers: {build.stderr[:200]}")
        raise AssertionError(build.stderr)
    run = subprocess.run([str(exe), "8000"], capture_output=True, text=True, timeout=120,
                         env=dict(os.environ, ASAN_OPTIONS="detect_leaks=1"))
    assert run.returncode == 0, run.stdout + run.stderr
    ok, count = run.stdout.split()
    assert ok == "ok" and int(count) > 1000     # most random programs validated and ran
