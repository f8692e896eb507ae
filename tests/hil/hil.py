#!/usr/bin/env python3
"""Hardware-in-the-loop harness: boots Debian's own kernel under qemu-system-x86_64 (TCG) from a
small initramfs holding busybox and the project's guest test binaries, loads kernel modules with
their options, runs the binaries, and powers off.

  hil.py boot  --cache DIR --out DIR --guest NAME=PATH ... --modules GROUP ... [--append ARGS]
  hil.py check --log FILE --suite SUITE [--suite ...]

`boot` fetches the kernel named by linux-image-amd64's dependency with `apt-get download` into the
cache (once), writes OUT/console.log, saves screendumps the guests ask for as OUT/NAME.ppm, and
exits 0 when every guest binary exited 0. `check` passes when the log shows the named GoogleTest
suites ran with every test passing. Guests talk to the host over /dev/ttyS1:
  guest: "@hil screendump NAME\\n"   host: takes a QEMU screendump, answers "@ok NAME\\n".
  guest: "@hil screendump NAME DEVICE\\n": the same of the display device with that QEMU id (--device).
--file puts further files into the initramfs (a program brings its shared libraries); --device adds
QEMU devices (a second display head).
New device tests (V4L2, USB) add a guest binary and a module group; nothing else changes.
"""
import argparse
import gzip
import json
import os
import re
import shutil
import socket
import stat
import subprocess
import sys
import threading
import time

# Module groups: modules loaded in this order with these options (insmod ignores options on the
# kernel command line, so the init script passes them). Dependencies are added from each
# module's own .modinfo "depends=" and loaded first.
MODULE_GROUPS = {
    "bochs": [("drm", ""), ("drm_kms_helper", "drm_fbdev_overalloc=200"), ("bochs", "")],
    "vfb": [("vfb", "vfb_enable=1 videomemorysize=16777216")],
    "vivid": [("vivid", "n_devs=1 node_types=0x10101")],
    "usb-gadget": [("dummy_hcd", ""), ("libcomposite", ""), ("usb_f_hid", "")],
    "usb-hid-host": [("usbhid", ""), ("hid_generic", "")],
}

TIMEOUT_S = 480


def log(message):
    print(f"hil: {message}", flush=True)


def fail(message):
    print(f"hil: ERROR: {message}", file=sys.stderr, flush=True)
    sys.exit(1)


# ---------------------------------------------------------------- kernel fetch (cached)

def apt_update():
    """Refreshes apt's lists (as root only): a fresh machine may have none, and old kernel
    versions leave the mirror."""
    if os.geteuid() != 0:
        return False
    log("running apt-get update to find the current kernel package")
    return subprocess.run(["apt-get", "update", "-qq"], capture_output=True).returncode == 0


def kernel_package(retry=True):
    pinned = os.environ.get("GAZELIGHT_HIL_KERNEL_PACKAGE")
    if pinned:
        return pinned
    try:
        out = subprocess.run(["apt-cache", "depends", "linux-image-amd64"], capture_output=True, text=True,
                             check=True).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        fail(f"cannot ask apt for linux-image-amd64's dependency ({e}); is this Debian with apt?")
    match = re.search(r"Depends:\s*(linux-image-[0-9][^\s]*)", out)
    if not match and retry and apt_update():
        return kernel_package(retry=False)
    if not match:
        fail("apt-cache knows no 'linux-image-amd64' dependency: run 'apt-get update' first "
             f"(apt-cache said: {out.strip() or 'nothing'})")
    return match.group(1)


def fetch_kernel(cache):
    package = kernel_package()
    root = os.path.join(cache, package)
    marker = os.path.join(root, ".complete")
    if os.path.exists(marker):
        return root, package
    os.makedirs(cache, exist_ok=True)
    for name in os.listdir(cache):
        if name.startswith(package + "_") and name.endswith(".deb"):
            os.remove(os.path.join(cache, name))
    log(f"downloading {package} with apt-get download into {cache}")
    started = time.time()
    result = subprocess.run(["apt-get", "download", package], cwd=cache, capture_output=True, text=True)
    if result.returncode != 0 and apt_update():
        package = kernel_package(retry=False)
        root = os.path.join(cache, package)
        marker = os.path.join(root, ".complete")
        result = subprocess.run(["apt-get", "download", package], cwd=cache, capture_output=True, text=True)
    debs = [n for n in os.listdir(cache) if n.startswith(package + "_") and n.endswith(".deb")]
    if result.returncode != 0 or not debs:
        fail(f"'apt-get download {package}' failed (exit {result.returncode}): "
             f"{(result.stderr or result.stdout).strip()}\n"
             "The HIL tests need Debian's kernel package: check the network to the Debian mirror and run "
             "'apt-get update'.")
    shutil.rmtree(root, ignore_errors=True)
    subprocess.run(["dpkg-deb", "-x", os.path.join(cache, debs[0]), root], check=True)
    os.remove(os.path.join(cache, debs[0]))
    open(marker, "w").close()
    log(f"kernel {package} fetched and unpacked in {time.time() - started:.1f} s")
    return root, package


def kernel_paths(root):
    boot = os.path.join(root, "boot")
    vmlinuz = [n for n in os.listdir(boot) if n.startswith("vmlinuz-")]
    if not vmlinuz:
        fail(f"no vmlinuz in {boot}")
    version = vmlinuz[0][len("vmlinuz-"):]
    return os.path.join(boot, vmlinuz[0]), os.path.join(root, "lib", "modules", version)


def pvh_kernel(vmlinuz):
    """The uncompressed ELF kernel inside a bzImage, cached beside it. QEMU boots it through its
    PVH entry point, which skips the real-mode setup and the in-guest decompression: about 12 s
    less under TCG for Debian's xz-compressed kernel. Falls back to the bzImage."""
    elf = vmlinuz.replace("vmlinuz-", "vmlinux-")
    if os.path.exists(elf):
        return elf
    import lzma
    data = open(vmlinuz, "rb").read()
    start = data.find(b"\xfd7zXZ\x00")
    if start < 0:
        log("kernel is not xz-compressed: booting the bzImage")
        return vmlinuz
    try:
        out = lzma.LZMADecompressor().decompress(data[start:])
    except lzma.LZMAError as e:
        log(f"cannot unpack the kernel ({e}): booting the bzImage")
        return vmlinuz
    if not out.startswith(b"\x7fELF") or b"Xen\x00" not in out:
        log("the unpacked kernel has no PVH note: booting the bzImage")
        return vmlinuz
    with open(elf + ".tmp", "wb") as f:
        f.write(out)
    os.replace(elf + ".tmp", elf)
    return elf


# ---------------------------------------------------------------- modules

def index_modules(module_dir):
    index = {}
    for directory, _, files in os.walk(module_dir):
        for name in files:
            for suffix in (".ko", ".ko.xz"):
                if name.endswith(suffix):
                    index[name[: -len(suffix)].replace("-", "_")] = os.path.join(directory, name)
    return index


def module_depends(path):
    if path.endswith(".xz"):
        import lzma
        data = lzma.open(path).read()
    else:
        data = open(path, "rb").read()
    match = re.search(rb"(?:^|\x00)depends=([^\x00]*)\x00", data)
    if not match or not match.group(1):
        return []
    return [d.decode().replace("-", "_") for d in match.group(1).split(b",") if d]


def module_load_order(groups, index):
    order, options, seen = [], {}, set()

    def visit(name, chain=()):
        if name in seen:
            return
        if name not in index:
            fail(f"module {name} is not in this kernel (needed by {' -> '.join(chain) or 'a group'})")
        for dep in module_depends(index[name]):
            visit(dep, chain + (name,))
        seen.add(name)
        order.append(name)

    for group in groups:
        if group not in MODULE_GROUPS:
            fail(f"unknown module group {group}; known: {', '.join(MODULE_GROUPS)}")
        for name, opts in MODULE_GROUPS[group]:
            if opts:
                options[name] = opts
            visit(name)
    return [(name, options.get(name, "")) for name in order]


# ---------------------------------------------------------------- initramfs (cpio newc, gzip)

class Cpio:
    def __init__(self):
        self.entries = {}

    def add(self, path, mode, data=b"", target=None):
        path = path.lstrip("/")
        parts = path.split("/")
        for i in range(1, len(parts)):
            parent = "/".join(parts[:i])
            self.entries.setdefault(parent, (stat.S_IFDIR | 0o755, b""))
        if target is not None:
            self.entries[path] = (stat.S_IFLNK | 0o777, target.encode())
        else:
            self.entries[path] = (mode, data)

    def add_file(self, path, source, mode=None):
        with open(source, "rb") as f:
            data = f.read()
        self.add(path, stat.S_IFREG | (mode if mode is not None else (os.stat(source).st_mode & 0o777)), data)

    def write(self, path):
        with gzip.open(path, "wb", compresslevel=3) as out:
            inode = 1
            for name in sorted(self.entries):
                mode, data = self.entries[name]
                self._entry(out, inode, name, mode, data)
                inode += 1
            self._entry(out, inode, "TRAILER!!!", 0, b"")

    @staticmethod
    def _entry(out, inode, name, mode, data):
        encoded = name.encode() + b"\x00"
        header = "070701" + "".join(f"{v:08x}" for v in (
            inode, mode, 0, 0, 1, 0, len(data), 0, 0, 0, 0, len(encoded), 0))
        out.write(header.encode() + encoded)
        out.write(b"\x00" * ((4 - (110 + len(encoded)) % 4) % 4))
        out.write(data)
        out.write(b"\x00" * ((4 - len(data) % 4) % 4))


def shared_libraries(binary):
    """Paths of the shared objects (and the dynamic loader) a binary needs; empty when static."""
    result = subprocess.run(["ldd", binary], capture_output=True, text=True)
    if result.returncode != 0:
        return []  # "not a dynamic executable"
    paths = []
    for line in result.stdout.splitlines():
        match = re.search(r"(?:=>\s*)?(/\S+)\s+\(0x", line)
        if match:
            paths.append(match.group(1))
        elif "not found" in line:
            fail(f"{binary} needs a library that is not installed: {line.strip()}")
    return paths


BUSYBOX_APPLETS = ["sh", "mount", "insmod", "poweroff", "cat", "sleep", "mkdir", "cut", "echo", "ls", "dmesg",
                   "uname", "kill"]


def build_initramfs(path, guests, modules, index, env, files=()):
    busybox = shutil.which("busybox") or "/bin/busybox"
    if not os.path.exists(busybox) or shared_libraries(busybox):
        fail("busybox-static is needed for the initramfs (apt-get install busybox-static)")
    cpio = Cpio()
    cpio.add_file("bin/busybox", busybox, 0o755)
    for applet in BUSYBOX_APPLETS:
        cpio.add("bin/" + applet, 0, target="busybox")
    for directory in ("proc", "sys", "dev", "tmp", "run"):
        cpio.add(directory, stat.S_IFDIR | 0o755)
    libraries = set()
    for name, binary in guests:
        cpio.add_file("hil/" + name, binary, 0o755)
        libraries.update(shared_libraries(binary))
    # Extra files (programs the guests start, their data): directories are copied whole; an ELF
    # program brings its shared libraries.
    for guest_path, source in files:
        sources = [(guest_path, source)]
        if os.path.isdir(source):
            sources = [(os.path.join(guest_path, os.path.relpath(os.path.join(d, n), source)), os.path.join(d, n))
                       for d, _, names in os.walk(source) for n in names]
        for target, host_file in sources:
            cpio.add_file(target, host_file)
            with open(host_file, "rb") as f:
                is_elf = f.read(4) == b"\x7fELF"
            if is_elf and os.access(host_file, os.X_OK):
                libraries.update(shared_libraries(host_file))
    for library in sorted(libraries):
        real = os.path.realpath(library)
        cpio.add_file(library, real, 0o755)
        # A library from a build tree under /tmp would be hidden by the guest's tmpfs there: every
        # library outside the system's directories is also in /hil/lib, on LD_LIBRARY_PATH.
        if not library.startswith(("/lib", "/usr/lib")):
            cpio.add_file("hil/lib/" + os.path.basename(library), real, 0o755)
    lines = ["#!/bin/sh",
             "export PATH=/bin GTEST_COLOR=no HOME=/tmp LD_LIBRARY_PATH=/hil/lib",
             *[f"export {k}={v}" for k, v in env],
             "mount -t proc proc /proc; mount -t sysfs sysfs /sys; mount -t devtmpfs devtmpfs /dev",
             "mount -t tmpfs tmpfs /tmp; mount -t configfs configfs /sys/kernel/config 2>/dev/null",
             "echo \"hil: /init at $(cut -d' ' -f1 /proc/uptime) s\""]
    for name, options in modules:
        cpio.add_file(f"lib/modules/{name}.ko" + (".xz" if index[name].endswith(".xz") else ""), index[name], 0o644)
        ko = f"/lib/modules/{name}.ko" + (".xz" if index[name].endswith(".xz") else "")
        lines.append(f"insmod {ko} {options} || echo 'hil: insmod {name} failed'")
    lines.append("echo \"hil: modules loaded at $(cut -d' ' -f1 /proc/uptime) s\"")
    lines.append("passed=0; failed=0")
    for name, _ in guests:
        lines += [f"echo 'hil: run {name}'",
                  f"/hil/{name}; rc=$?",
                  f"echo \"hil: {name} exited $rc at $(cut -d' ' -f1 /proc/uptime) s\"",
                  "if [ $rc -eq 0 ]; then passed=$((passed+1)); else failed=$((failed+1)); fi"]
    lines += ["echo \"hil-summary: $passed passed, $failed failed\"", "poweroff -f"]
    cpio.add("init", stat.S_IFREG | 0o755, ("\n".join(lines) + "\n").encode())
    cpio.write(path)


# ---------------------------------------------------------------- QEMU

class Qmp:
    def __init__(self, path):
        self.sock = connect_unix(path)
        self.file = self.sock.makefile("rw")
        self._read()  # greeting
        self.command("qmp_capabilities")

    def _read(self):
        while True:
            line = self.file.readline()
            if not line:
                raise RuntimeError("QMP connection closed")
            message = json.loads(line)
            if "event" not in message:
                return message

    def command(self, name, **arguments):
        self.file.write(json.dumps({"execute": name, "arguments": arguments}) + "\n")
        self.file.flush()
        reply = self._read()
        if "error" in reply:
            raise RuntimeError(f"QMP {name}: {reply['error']}")
        return reply.get("return")


def connect_unix(path, timeout=20.0):
    deadline = time.time() + timeout
    while True:
        try:
            sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
            sock.connect(path)
            return sock
        except OSError:
            sock.close()
            if time.time() > deadline:
                raise
            time.sleep(0.05)


def serve_control(sock, qmp, out_dir, lock):
    """Answers the guests' requests on the second serial line."""
    buffer = b""
    while True:
        try:
            data = sock.recv(4096)
        except OSError:
            return
        if not data:
            return
        buffer += data
        while b"\n" in buffer:
            line, buffer = buffer.split(b"\n", 1)
            text = line.decode(errors="replace").strip()
            match = re.fullmatch(r"@hil screendump ([A-Za-z0-9._-]+)(?: ([A-Za-z0-9_-]+))?", text)
            if not match:
                continue
            name, device = match.group(1), match.group(2)
            path = os.path.join(out_dir, name + ".ppm")
            with lock:
                try:
                    qmp.command("screendump", filename=path, **({"device": device} if device else {}))
                    answer = f"@ok {name}\n"
                except RuntimeError as e:
                    answer = f"@error {name} {e}\n"
            sock.sendall(answer.encode())


def boot(args):
    out_dir = os.path.abspath(args.out)
    shutil.rmtree(out_dir, ignore_errors=True)
    os.makedirs(out_dir)
    for tool in ("qemu-system-x86_64",):
        if not shutil.which(tool):
            fail(f"{tool} not found (apt-get install qemu-system-x86)")
    root, package = fetch_kernel(os.path.abspath(args.cache))
    vmlinuz, module_dir = kernel_paths(root)
    kernel = pvh_kernel(vmlinuz)
    index = index_modules(module_dir)
    modules = module_load_order(args.modules, index)
    guests = []
    for spec in args.guest:
        name, _, path = spec.partition("=")
        if not os.path.isfile(path):
            fail(f"guest binary {path} does not exist (build it first)")
        guests.append((name, path))
    initrd = os.path.join(out_dir, "initrd.cpio.gz")
    started = time.time()
    files = []
    for spec in args.file:
        guest_path, _, source = spec.partition("=")
        if not guest_path or not os.path.exists(source):
            fail(f"--file {spec}: expected GUEST_PATH=HOST_PATH of an existing file or directory")
        files.append((guest_path, source))
    build_initramfs(initrd, guests, modules, index, [e.split("=", 1) for e in args.env], files)
    log(f"initramfs {os.path.getsize(initrd) / 1e6:.1f} MB built in {time.time() - started:.1f} s "
        f"({package}; modules: {' '.join(n for n, _ in modules)})")

    qmp_path = os.path.join(out_dir, "qmp.sock")
    control_path = os.path.join(out_dir, "control.sock")
    command = ["qemu-system-x86_64", "-accel", "tcg,thread=multi", "-smp", "2", "-m", "512M",
               "-nodefaults", "-no-reboot", "-display", "none", "-vga", "std", "-net", "none",
               "-kernel", kernel, "-initrd", initrd,
               "-append", f"console=ttyS0 panic=-1 loglevel=4 {args.append}".strip(),
               "-serial", "stdio",
               "-chardev", f"socket,id=hilctl,path={control_path},server=on,wait=off",
               "-serial", "chardev:hilctl",
               "-qmp", f"unix:{qmp_path},server=on,wait=off"]
    for device in args.device:
        command += ["-device", device]
    console_path = os.path.join(out_dir, "console.log")
    started = time.time()
    qemu = subprocess.Popen(command, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    try:
        qmp = Qmp(qmp_path)
        control = connect_unix(control_path)
    except (OSError, RuntimeError) as e:
        qemu.kill()
        fail(f"cannot talk to QEMU: {e}; it said: {qemu.stdout.read().decode(errors='replace')}")
    threading.Thread(target=serve_control, args=(control, qmp, out_dir, threading.Lock()), daemon=True).start()
    summary = None
    first_output = None
    timed_out = threading.Event()

    def watchdog():
        timed_out.set()
        qemu.kill()

    timer = threading.Timer(TIMEOUT_S, watchdog)
    timer.start()
    with open(console_path, "w") as console:
        for raw in qemu.stdout:
            line = raw.decode(errors="replace").rstrip("\r\n")
            if first_output is None:
                first_output = time.time() - started
            console.write(line + "\n")
            print(line, flush=True)
            if line.startswith("hil-summary:"):
                summary = line
    qemu.wait()
    timer.cancel()
    elapsed = time.time() - started
    if timed_out.is_set():
        fail(f"the guest did not power off within {TIMEOUT_S} s: see the console log above")
    log(f"QEMU ran {elapsed:.1f} s (first console output after {first_output or 0:.1f} s, exit "
        f"{qemu.returncode}); console log {console_path}")
    if summary is None:
        fail("the guest printed no summary line (kernel panic or a guest crash?): see the console log above")
    match = re.match(r"hil-summary: (\d+) passed, (\d+) failed", summary)
    if not match or int(match.group(2)) != 0 or int(match.group(1)) != len(guests):
        fail(f"guest binaries failed: {summary}")
    log(f"all {len(guests)} guest binaries passed")


def check(args):
    with open(args.log, errors="replace") as f:
        text = f.read()
    ok = True
    for suite in args.suite:
        passed = re.findall(rf"^\[       OK \] {re.escape(suite)}\.(\S+)", text, re.M)
        failed = re.findall(rf"^\[  FAILED  \] {re.escape(suite)}\.(\S+) \(", text, re.M)
        skipped = re.findall(rf"^\[  SKIPPED \] {re.escape(suite)}\.(\S+)", text, re.M)
        if failed or skipped or not passed:
            ok = False
            print(f"{suite}: {len(passed)} passed, {len(failed)} failed {failed}, {len(skipped)} skipped {skipped}"
                  + ("" if passed or failed else " (the suite did not run: see the hil.boot output)"))
        else:
            print(f"{suite}: {len(passed)} passed ({', '.join(passed)})")
    sys.exit(0 if ok else 1)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    b = sub.add_parser("boot")
    b.add_argument("--cache", required=True)
    b.add_argument("--out", required=True)
    b.add_argument("--guest", action="append", default=[], help="NAME=PATH of a guest binary")
    b.add_argument("--modules", action="append", default=[], help="module group to load")
    b.add_argument("--append", default="", help="extra kernel command line")
    b.add_argument("--env", action="append", default=[], help="KEY=VALUE exported to the guests")
    b.add_argument("--file", action="append", default=[],
                   help="GUEST_PATH=HOST_PATH: a file or directory put into the initramfs (programs bring their libraries)")
    b.add_argument("--device", action="append", default=[], help="an extra QEMU -device (e.g. bochs-display,id=NAME)")
    c = sub.add_parser("check")
    c.add_argument("--log", required=True)
    c.add_argument("--suite", action="append", required=True)
    args = parser.parse_args()
    boot(args) if args.command == "boot" else check(args)


if __name__ == "__main__":
    main()
