"""How the `fuzzy` CLI writes and reads files (issue #12 items 4, 6, 7): devices, FIFOs,
symbolic links and stdout as output targets; a UTF-8 byte-order mark in every input format;
`eval --csv` streaming in bounded memory. Run by ctest, one case per test:

    check_writes.py FUZZY RULES_DIR CASE

Device cases never touch a device node of the system: they write through a private node made
with mknod (as root) or through a symbolic link to /dev/full (which the old writer replaced
with a regular file: the link, never the device).
"""

import os
import resource
import stat
import subprocess
import sys
import tempfile
import threading

EXE, RULES, CASE = sys.argv[1], sys.argv[2], sys.argv[3]
TIPPER = os.path.join(RULES, "tipper.json")
BOM = b"\xef\xbb\xbf"
failures = []
WORK = None  # the CLI's working directory, a temporary one (set below)


def check(condition, what):
    if not condition:
        failures.append(what)


def run(*args, stdin=None, stdout=subprocess.PIPE):
    p = subprocess.run([EXE, *args], input=stdin, stdout=stdout, stderr=subprocess.PIPE,
                       cwd=WORK)
    return p.returncode, p.stdout, p.stderr.decode(errors="replace")


def private_device(tmp, name, minor):
    """A character device node like /dev/full (1, 7) or /dev/null (1, 3) in tmp, or None."""
    path = os.path.join(tmp, name)
    try:
        os.mknod(path, 0o666 | stat.S_IFCHR, os.makedev(1, minor))
        return path
    except OSError:
        return None


def is_char_device(path):
    return stat.S_ISCHR(os.lstat(path).st_mode)


def case_device_full(tmp):
    targets = []
    link = os.path.join(tmp, "full_link.fll")
    os.symlink("/dev/full", link)
    targets.append(link)
    node = private_device(tmp, "full_node", 7)
    if node:
        targets.append(node)
    for target in targets:
        rc, _, err = run("convert", TIPPER, target, "--to", "fll")
        check(rc == 1 and "No space left on device" in err, f"convert to {target}: {rc} {err!r}")
        rc, _, err = run("surface", TIPPER, "--x", "service", "--y", "food", "--output", "tip",
                         "--svg", target, "--steps", "5")
        check(rc == 1 and "No space left on device" in err, f"surface to {target}: {rc} {err!r}")
    check(os.path.islink(link) and os.readlink(link) == "/dev/full",
          "the link to /dev/full was replaced")
    if node:
        check(is_char_device(node), "the device node was replaced by a regular file")
    # stdout on a full device: exit 1 too.
    with open("/dev/full", "wb") as full:
        rc, _, err = run("convert", TIPPER, "-", "--to", "fll", stdout=full)
    check(rc == 1 and "cannot write" in err, f"convert - > /dev/full: {rc} {err!r}")


def case_device_null(tmp):
    target = private_device(tmp, "null_node", 3)
    if target is None:
        target = os.path.join(tmp, "null_link.fll")
        os.symlink("/dev/null", target)
    rc, _, err = run("convert", TIPPER, target, "--to", "fll")
    check(rc == 0, f"convert to {target}: {rc} {err!r}")
    check(os.path.islink(target) or is_char_device(target), f"{target} was replaced")


def case_fifo(tmp):
    fifo = os.path.join(tmp, "out.fll")
    os.mkfifo(fifo)
    # A reader opened first (non-blocking), so the writer's open never blocks; the rulebase
    # (about 3 KB) fits in the pipe's buffer.
    reader = os.open(fifo, os.O_RDONLY | os.O_NONBLOCK)
    try:
        rc, _, err = run("convert", TIPPER, fifo)
        check(rc == 0, f"convert to a FIFO: {rc} {err!r}")
        data = b""
        try:
            while chunk := os.read(reader, 65536):
                data += chunk
        except BlockingIOError:
            pass
    finally:
        os.close(reader)
    check(data.startswith(b"Engine: tipper\n"), f"the FIFO's reader got {data[:40]!r}")
    check(stat.S_ISFIFO(os.lstat(fifo).st_mode), "the FIFO was replaced by a regular file")


def case_symlink(tmp):
    real_dir = os.path.join(tmp, "real")
    os.mkdir(real_dir)
    real = os.path.join(real_dir, "tipper.fll")
    with open(real, "w") as f:
        f.write("old\n")
    os.chmod(real, 0o640)
    # A chain: tmp/a.fll -> real/b.fll -> tipper.fll (relative to real/).
    os.symlink("tipper.fll", os.path.join(real_dir, "b.fll"))
    os.symlink(os.path.join("real", "b.fll"), os.path.join(tmp, "a.fll"))
    rc, _, err = run("convert", TIPPER, os.path.join(tmp, "a.fll"))
    check(rc == 0, f"convert through links: {rc} {err!r}")
    check(os.path.islink(os.path.join(tmp, "a.fll")), "the first link was replaced")
    check(os.path.islink(os.path.join(real_dir, "b.fll")), "the second link was replaced")
    with open(real) as f:
        check(f.read().startswith("Engine: tipper\n"), "the link's target was not rewritten")
    check(stat.S_IMODE(os.stat(real).st_mode) == 0o640, "the target lost its permissions")
    check(sorted(os.listdir(real_dir)) == ["b.fll", "tipper.fll"], "temporary files left")
    # A dangling link: its target is created.
    os.symlink("new.json", os.path.join(tmp, "dangling.json"))
    rc, _, err = run("convert", TIPPER, os.path.join(tmp, "dangling.json"))
    check(rc == 0 and os.path.isfile(os.path.join(tmp, "new.json")), f"dangling: {rc} {err!r}")
    check(os.path.islink(os.path.join(tmp, "dangling.json")), "the dangling link was replaced")


def case_regular(tmp):
    out = os.path.join(tmp, "t.fis")
    with open(out, "w") as f:
        f.write("old\n")
    rc, _, err = run("convert", os.path.join(RULES, "tsukamoto.json"), out)
    check(rc == 0, f"convert over a file: {rc} {err!r}")
    with open(out) as f:
        check(f.read().startswith("[System]"), "the regular file was not replaced")
    check(os.listdir(tmp) == ["t.fis"], f"temporary files left: {os.listdir(tmp)}")
    rc, _, err = run("convert", TIPPER, tmp, "--to", "fll")
    check(rc == 1 and "is a directory" in err, f"a directory as OUT: {rc} {err!r}")
    # stdout, named "-".
    rc, out_text, err = run("convert", TIPPER, "-", "--to", "fll")
    check(rc == 0 and out_text.startswith(b"Engine: tipper\n"), f"convert -: {rc} {err!r}")
    rc, out_text, err = run("surface", TIPPER, "--x", "service", "--y", "food", "--output",
                            "tip", "--svg", "-", "--steps", "5")
    check(rc == 0 and out_text.startswith(b"<?xml") and out_text.rstrip().endswith(b"</svg>"),
          f"surface --svg -: {rc} {out_text[:60]!r} {err!r}")


def case_read_directory(tmp):
    d = os.path.join(tmp, "dir.json")
    os.mkdir(d)
    rc, _, err = run("check", d)
    check(rc == 1 and f"{d}: cannot read: is a directory" in err, f"check a directory: {err!r}")
    rc, _, err = run("check", tmp, "--from", "fll")
    check(rc == 1 and "is a directory" in err, f"check a directory as FLL: {err!r}")


def case_bom(tmp):
    # tsukamoto.json is one every format can hold (tipper's two blocks do not fit FIS).
    source = os.path.join(RULES, "tsukamoto.json")
    for fmt in ("json", "fll", "fis", "fcl"):
        plain = os.path.join(tmp, "plain." + fmt)
        rc, _, err = run("convert", source, plain)
        check(rc == 0, f"convert to {fmt}: {err!r}")
        with open(plain, "rb") as f:
            text = f.read()
        with_bom = os.path.join(tmp, "bom." + fmt)
        with open(with_bom, "wb") as f:
            f.write(BOM + text)
        rc_plain, out_plain, _ = run("eval", plain, "level=70", "inflow=4")
        rc, out_bom, err = run("eval", with_bom, "level=70", "inflow=4")
        check(rc == 0 and rc_plain == 0 and out_bom == out_plain,
              f"{fmt} with a byte-order mark: {rc} {err!r}")
    rc, out, err = run("eval", TIPPER, "--csv", stdin=BOM + b"service,food\n3,8\n")
    check(rc == 0 and out.startswith(b"service,food,tip,tip_tsk\n3,8,"),
          f"CSV header with a byte-order mark: {rc} {err!r}")
    # Only a leading mark: one inside a name is still part of it.
    rc, _, err = run("eval", TIPPER, "--csv", stdin=b"food," + BOM + b"service\n3,8\n")
    check(rc == 1 and "unknown column" in err, f"a mark inside the header: {rc} {err!r}")


def case_stream(tmp):
    """2e6 rows through a pipe: the old CLI held them all (about 250 MB); streaming stays in
    a few MB. The bound checked is the child's peak RSS, far above the streaming figure."""
    rows = 2_000_000
    limit_kb = 64 * 1024
    p = subprocess.Popen([EXE, "eval", TIPPER, "--csv"], stdin=subprocess.PIPE,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE)

    def feed():
        block = b"3,8\n" * 10000
        p.stdin.write(b"service,food\n")
        for _ in range(rows // 10000):
            p.stdin.write(block)
        p.stdin.close()

    feeder = threading.Thread(target=feed)
    feeder.start()
    lines = 0
    first = b""
    while chunk := p.stdout.read(1 << 20):
        if not first:
            first = chunk[:200]
        lines += chunk.count(b"\n")
    feeder.join()
    err = p.stderr.read().decode(errors="replace")
    rc = p.wait()
    peak_kb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    check(rc == 0, f"exit {rc}: {err!r}")
    check(lines == rows + 1, f"{lines} lines out for {rows} rows")
    check(first.startswith(b"service,food,tip,tip_tsk\n3,8,"), f"output starts {first[:60]!r}")
    check(peak_kb < limit_kb, f"peak RSS {peak_kb} KB for {rows} rows (bound {limit_kb} KB)")
    # A bad row after the first block: the blocks before it are written, then exit 1.
    bad_at = 40_000
    data = b"service,food\n" + b"3,8\n" * bad_at + b"x,8\n" + b"3,8\n" * 10
    rc, out, err = run("eval", TIPPER, "--csv", stdin=data)
    check(rc == 1 and f"stdin:{bad_at + 2}: column 'service': not a number: 'x'" in err,
          f"bad row: {rc} {err!r}")
    written = out.count(b"\n")
    check(written == 1 + 2 * 16384, f"bad row: {written} lines written")


CASES = {name[5:]: f for name, f in globals().items() if name.startswith("case_")}
with tempfile.TemporaryDirectory() as tmp, tempfile.TemporaryDirectory() as WORK:
    CASES[CASE](tmp)
for f in failures:
    print("FAIL:", f)
print(f"{'FAILED' if failures else 'passed'}: {CASE}, {len(failures)} failure(s)")
sys.exit(1 if failures else 0)
