#!/usr/bin/env bash
# Checks docker/Dockerfile and docker/compose.yaml without a Docker engine.
#
# A small interpreter of the Dockerfile instructions reads the real docker/Dockerfile and builds
# each stage it needs in a folder: FROM debian:12 / debian:12-slim is a fresh debootstrap'd
# bookworm root (minbase, like the official images; -slim also gets their path excludes), ENV,
# ARG, WORKDIR, USER, COPY (the build context filtered by docker/Dockerfile.dockerignore, or
# --from=STAGE) are applied by the script, RUN lines run chrooted (/bin/sh -c, Docker's default
# shell) in private mount/IPC/UTS namespaces with /proc, /dev, /sys, /dev/shm, /etc/resolv.conf
# and /etc/hosts mounted, the stage's ENV exported and WORKDIR as cwd. Then, in the runtime root,
# as the image's USER and with the image's ENV and WORKDIR: ldd of every executable the image
# ships (no "not found"), `cipher-server --help`, `cipher --help`, and the compose.yaml demo:
# each service (entrypoint/command/user/environment/volumes from compose.yaml) is a process
# chrooted into the runtime root with its own mount/IPC namespace and /dev/shm; all of them share
# one private network namespace with only loopback (like `network_mode: host` on a host of their
# own, isolated from other DDS traffic on this machine); a service without `init: true` is PID 1
# of its own PID namespace. The one-shot service must exit 0 with a solved, valid plan; the server
# then gets its stop signal from outside and must exit 0 within stop_grace_period. Last, the
# image's bare ENTRYPOINT as PID 1 (default SHM+UDP profile) with a client sharing a 64 MB
# /dev/shm, as `docker run --ipc=host --network=host` would have it.
#
# The debootstrap result is cached as a tarball, the root after each RUN as a layer keyed like
# Docker's cache (parent, instruction, content of copied files); use --no-cache after changing
# how this script emulates a step.
#
# Usage (root): scripts/docker_check.sh [--no-cache] [--fresh-base] [--jobs N] [--verbose] [--clean]
#   --no-cache    rebuild every layer (the debootstrap tarball stays cached)
#   --fresh-base  debootstrap again instead of using the cached tarball
#   --jobs N      CPUs the RUN steps may use, so $(nproc) in the Dockerfile says N (default 2)
#   --verbose     stream RUN output (otherwise it goes to log files, shown on failure)
#   --clean       delete the work folder and exit
# Work folder: $DOCKER_CHECK_DIR (default /work/scratch/docker-check). Mirror: $DEBIAN_MIRROR.
# RUN steps are niced (15). Exit 0 when every check passed.
set -euo pipefail

# All in a function: bash parses it whole, so editing this file during a run cannot break the run.
main() {
repo="$(cd "$(dirname "$0")/.." && pwd)"
work="${DOCKER_CHECK_DIR:-/work/scratch/docker-check}"

if [ "$(id -u)" -ne 0 ]; then
  echo "docker_check: needs root (debootstrap, chroot, namespaces)" >&2
  exit 2
fi
for arg in "$@"; do
  if [ "$arg" = "--clean" ]; then
    rm -rf --one-file-system "$work"
    echo "docker_check: removed $work"
    exit 0
  fi
done

# Host tools: debootstrap, python3 with PyYAML (compose.yaml), iproute2 (loopback in the private
# network namespace), util-linux/coreutils/tar (present on Debian).
need=()
command -v debootstrap >/dev/null || need+=(debootstrap)
command -v python3 >/dev/null || need+=(python3)
python3 -c 'import yaml' 2>/dev/null || need+=(python3-yaml)
command -v ip >/dev/null || need+=(iproute2)
if [ ${#need[@]} -gt 0 ]; then
  echo "docker_check: installing ${need[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
fi

mkdir -p "$work"
exec 9>"$work/lock"
if ! flock -n 9; then
  echo "docker_check: another run holds $work/lock" >&2
  exit 2
fi

# Every mount is made in a private mount namespace of a child process and goes away with it; this
# is the safety net should one ever have leaked into ours.
cleanup_mounts() {
  local m
  awk -v w="$work/" 'index($5, w) == 1 { print $5 }' /proc/self/mountinfo | sort -r | while read -r m; do
    umount -l "$m" 2>/dev/null || true
  done
}
trap cleanup_mounts EXIT

python3 - "$repo" "$work" "$@" <<'PY' || return $?
import argparse, ctypes, fcntl, hashlib, json, os, re, shlex, shutil, signal, stat, subprocess, sys, time
import yaml

REPO, WORK = sys.argv[1], sys.argv[2]
ap = argparse.ArgumentParser(prog="docker_check.sh")
ap.add_argument("--no-cache", action="store_true")
ap.add_argument("--fresh-base", action="store_true")
ap.add_argument("--jobs", type=int, default=2)
ap.add_argument("--verbose", action="store_true")
ap.add_argument("--clean", action="store_true")
ARGS = ap.parse_args(sys.argv[3:])

DOCKERFILE = os.path.join(REPO, "docker/Dockerfile")
COMPOSE = os.path.join(REPO, "docker/compose.yaml")
MIRROR = os.environ.get("DEBIAN_MIRROR", "http://deb.debian.org/debian")
SECURITY = os.environ.get("DEBIAN_SECURITY_MIRROR", "http://deb.debian.org/debian-security")
# Bump when the emulation of the base image changes: invalidates the layer cache.
BASE_VERSION = "1"
T0 = time.monotonic()


def log(msg):
    print(f"[{time.monotonic() - T0:7.1f}s] {msg}", flush=True)


class CheckError(Exception):
    pass


def sh(argv, **kw):
    return subprocess.run(argv, check=True, **kw)


# ---------------------------------------------------------------- namespaces and mounts (libc)
LIBC = ctypes.CDLL(None, use_errno=True)
MS_RDONLY, MS_NOSUID, MS_NODEV, MS_NOEXEC = 1, 2, 4, 8
MS_REMOUNT, MS_BIND, MS_REC, MS_PRIVATE = 32, 4096, 16384, 1 << 18
CLONE_NEWNS, CLONE_NEWUTS, CLONE_NEWIPC, CLONE_NEWNET = 0x20000, 0x04000000, 0x08000000, 0x40000000
CLONE_NEWPID = 0x20000000


def _check(rc, what):
    if rc != 0:
        e = ctypes.get_errno()
        raise OSError(e, f"{what}: {os.strerror(e)}")


def mount(src, target, fstype=None, flags=0, data=None):
    enc = lambda s: s.encode() if isinstance(s, str) else s
    _check(LIBC.mount(enc(src), enc(target), enc(fstype), ctypes.c_ulong(flags), enc(data)),
           f"mount {src} {target}")


def unshare(flags):
    _check(LIBC.unshare(flags), "unshare")


def sethostname(name):
    b = name.encode()
    _check(LIBC.sethostname(b, len(b)), "sethostname")


# ---------------------------------------------------------------- paths inside a root
def in_root(root, path, follow_last=True):
    """Host path of container path `path` in `root`, following symlinks the way the container
    would (absolute targets stay inside root)."""
    parts = [p for p in path.split("/") if p not in ("", ".")]
    resolved = []
    hops = 0
    while parts:
        p = parts.pop(0)
        if p == "..":
            if resolved:
                resolved.pop()
            continue
        cand = os.path.join(root, *resolved, p)
        if os.path.islink(cand) and (parts or follow_last):
            hops += 1
            if hops > 40:
                raise CheckError(f"symlink loop at {path} in {root}")
            target = os.readlink(cand)
            if target.startswith("/"):
                resolved = []
            parts = [q for q in target.split("/") if q not in ("", ".")] + parts
            continue
        resolved.append(p)
    return os.path.join(root, *resolved)


def read_db(root, name):
    rows = []
    try:
        with open(in_root(root, f"/etc/{name}")) as f:
            for line in f:
                if line.strip() and not line.startswith("#"):
                    rows.append(line.rstrip("\n").split(":"))
    except FileNotFoundError:
        pass
    return rows


def resolve_user(root, spec):
    """USER / compose `user:` value -> (uid, gid, groups, home)."""
    spec = spec or "root"
    user, _, group = spec.partition(":")
    passwd, groups = read_db(root, "passwd"), read_db(root, "group")
    ent = next((r for r in passwd if r[0] == user or (user.isdigit() and r[2] == user)), None)
    if ent is None and not user.isdigit():
        raise CheckError(f"user '{user}' not in the image's /etc/passwd")
    uid = int(user) if user.isdigit() else int(ent[2])
    name = ent[0] if ent else None
    home = ent[5] if ent else "/"
    if group:
        g = next((r for r in groups if r[0] == group or r[2] == group), None)
        if g is None and not group.isdigit():
            raise CheckError(f"group '{group}' not in the image's /etc/group")
        gid = int(group) if group.isdigit() else int(g[2])
        extra = []
    else:
        gid = int(ent[3]) if ent else 0
        extra = [int(r[2]) for r in groups if name and len(r) > 3 and name in r[3].split(",")]
    return uid, gid, sorted(set([gid] + extra)), home


def mkdirs(root, path, uid=0, gid=0):
    """mkdir -p of a container path; new directories get uid:gid."""
    parts = [p for p in path.split("/") if p]
    cur = "/"
    for p in parts:
        cur = os.path.join(cur, p)
        host = in_root(root, cur)
        if not os.path.isdir(host):
            os.mkdir(host, 0o755)
            os.chown(host, uid, gid)
    return in_root(root, path)


# ---------------------------------------------------------------- running in a root
HOSTS = os.path.join(WORK, "run", "hosts")


def container_env(cfg_env, extra=(), home="/root", hostname=None):
    env = dict(cfg_env)
    env.update(extra)
    env.setdefault("HOME", home)
    if hostname:
        env.setdefault("HOSTNAME", hostname)
    return env


def reap_as_parent(child):
    """The process between us and a PID 1 in its own PID namespace: passes our signals on (from
    outside that namespace, as `docker stop` does) and exits with the child's status."""
    for fd in os.listdir("/proc/self/fd"):  # what exec would close (Popen's error pipe above all)
        try:
            if fcntl.fcntl(int(fd), fcntl.F_GETFD) & fcntl.FD_CLOEXEC:
                os.close(int(fd))
        except OSError:
            pass
    for s in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP, signal.SIGQUIT, signal.SIGUSR1, signal.SIGUSR2):
        signal.signal(s, lambda n, _f: os.kill(child, n))
    try:
        _, status = os.waitpid(child, 0)
    except ChildProcessError:
        os._exit(125)
    code = os.waitstatus_to_exitcode(status)
    os._exit(code if code >= 0 else 128 - code)


def pid1_pid(p):
    """Host pid of the PID 1 under a spawn(..., pid1=True) process, or None."""
    for _ in range(50):
        try:
            with open(f"/proc/{p.pid}/task/{p.pid}/children") as f:
                kids = f.read().split()
            if kids:
                return int(kids[0])
        except OSError:
            return None
        time.sleep(0.02)
    return None


def spawn(root, argv, env, cwd, user, hostname, nice=False, binds=(), stdout=None, stderr=None, shm=None,
          pid1=False):
    """Starts argv chrooted into root: private mount/UTS/IPC namespaces, fresh /proc, host /dev
    (bound, without its submounts), a new devpts, a 64 MB /dev/shm, read-only /sys, the host's
    resolv.conf, a generated hosts file, `binds` [(host dir, container dir)]. shm: a host folder
    to use as /dev/shm instead (shared between processes, like --ipc=host). pid1: argv runs as
    PID 1 of a new PID namespace (a container without --init), under a process that passes
    signals on. Network: the caller's namespace."""
    uid, gid, groups, _ = resolve_user(root, user)
    binds = [(src, mkdirs(root, dst)) for src, dst in binds]
    for f in ("/etc/resolv.conf", "/etc/hosts"):
        h = in_root(root, f)
        if not os.path.exists(h):
            open(h, "w").close()
    for d in ("/proc", "/dev", "/sys"):
        mkdirs(root, d)
    cpus = sorted(os.sched_getaffinity(0))[: max(1, ARGS.jobs)] if nice else None

    def pre():
        try:
            if nice:
                os.nice(15)
                os.sched_setaffinity(0, cpus)
            unshare(CLONE_NEWNS | CLONE_NEWUTS | CLONE_NEWIPC | (CLONE_NEWPID if pid1 else 0))
            mount(None, "/", None, MS_REC | MS_PRIVATE)
            sethostname(hostname)
            if pid1:
                child = os.fork()
                if child:
                    reap_as_parent(child)
            r = lambda p: os.path.join(root, p.lstrip("/"))
            mount("proc", r("/proc"), "proc", MS_NOSUID | MS_NODEV | MS_NOEXEC)
            mount("/dev", r("/dev"), None, MS_BIND)
            if os.path.isdir(r("/dev/pts")):
                mount("devpts", r("/dev/pts"), "devpts", MS_NOSUID | MS_NOEXEC,
                      "newinstance,ptmxmode=0666,mode=0620,gid=5")
                mount(r("/dev/pts/ptmx"), r("/dev/ptmx"), None, MS_BIND)
            if shm:
                mount(shm, r("/dev/shm"), None, MS_BIND)
            else:
                mount("shm", r("/dev/shm"), "tmpfs", MS_NOSUID | MS_NODEV | MS_NOEXEC, "size=64m,mode=1777")
            mount("/sys", r("/sys"), None, MS_BIND | MS_REC)
            mount(None, r("/sys"), None, MS_BIND | MS_REMOUNT | MS_RDONLY)
            mount("/etc/resolv.conf", in_root(root, "/etc/resolv.conf"), None, MS_BIND)
            mount(HOSTS, in_root(root, "/etc/hosts"), None, MS_BIND)
            for src, dst in binds:
                mount(src, dst, None, MS_BIND)
            os.chroot(root)
            os.chdir(cwd)
            os.setgroups(groups)
            os.setgid(gid)
            os.setuid(uid)
        except BaseException as e:  # the child's message, else Popen only says "preexec_fn"
            os.write(2, f"docker_check: container set-up failed: {e}\n".encode())
            raise

    return subprocess.Popen(argv, env=env, preexec_fn=pre, stdin=subprocess.DEVNULL,
                            stdout=stdout, stderr=stderr)


def run_logged(proc, logpath):
    """Copies proc's output to logpath (and to our stdout with --verbose); returns the exit code."""
    last = time.monotonic()
    lines = 0
    with open(logpath, "wb") as out:
        for line in proc.stdout:
            out.write(line)
            lines += 1
            if ARGS.verbose:
                sys.stdout.buffer.write(line)
                sys.stdout.flush()
            elif time.monotonic() - last > 60:
                last = time.monotonic()
                log(f"  ... running, {lines} lines, last: {line.decode(errors='replace').strip()[:100]}")
    return proc.wait()


def tail(path, n=60):
    with open(path, errors="replace") as f:
        return "".join(f.readlines()[-n:])


# ---------------------------------------------------------------- Dockerfile parser
def logical_lines(text):
    lines = text.split("\n")
    # Parser directives: only the default escape character is supported.
    for line in lines:
        m = re.match(r"#\s*(\w+)\s*=\s*(\S+)", line)
        if not m:
            break
        if m.group(1).lower() == "escape" and m.group(2) != "\\":
            raise CheckError("Dockerfile: '# escape=' other than backslash is not supported")
    out, cur, start = [], None, 0
    for no, line in enumerate(lines, 1):
        if re.match(r"\s*#", line):
            continue  # comments go before continuation handling, as in Docker
        if cur is None:
            if not line.strip():
                continue
            cur, start = "", no
        stripped = line.rstrip()
        if stripped.endswith("\\"):
            cur += stripped[:-1]
            continue
        cur += line
        out.append((start, cur.strip()))
        cur = None
    if cur is not None and cur.strip():
        out.append((start, cur.strip()))
    return out


def expand(s, env):
    """Docker's variable substitution: $V, ${V}, ${V:-w}, ${V:+w}, \\$ escapes."""
    out, i = [], 0
    while i < len(s):
        c = s[i]
        if c == "\\" and i + 1 < len(s) and s[i + 1] == "$":
            out.append("$")
            i += 2
        elif c == "$":
            m = re.match(r"\$\{([A-Za-z_][A-Za-z0-9_]*)(?:(:[-+])([^}]*))?\}|\$([A-Za-z_][A-Za-z0-9_]*)", s[i:])
            if not m:
                out.append(c)
                i += 1
                continue
            name = m.group(1) or m.group(4)
            val = env.get(name, "")
            if m.group(2) == ":-":
                val = val or expand(m.group(3), env)
            elif m.group(2) == ":+":
                val = expand(m.group(3), env) if val else ""
            out.append(val)
            i += m.end()
        else:
            out.append(c)
            i += 1
    return "".join(out)


def split_flags(args):
    flags = {}
    while True:
        m = re.match(r"--([a-z-]+)(?:=(\S*))?\s*", args)
        if not m:
            return flags, args
        flags[m.group(1)] = m.group(2) if m.group(2) is not None else "true"
        args = args[m.end():]


def json_form(args):
    if args.startswith("["):
        try:
            v = json.loads(args)
            if isinstance(v, list) and all(isinstance(x, str) for x in v):
                return v
        except ValueError:
            pass
    return None


class Stage:
    def __init__(self, index, base, name, line):
        self.index, self.base, self.name, self.line = index, base, name, line
        self.instrs = []  # (line number, INSTRUCTION, raw args)

    @property
    def label(self):
        return self.name or str(self.index)


def parse_dockerfile(path):
    with open(path) as f:
        text = f.read()
    stages, global_args = [], {}
    for no, line in logical_lines(text):
        m = re.match(r"(\S+)\s*(.*)$", line, re.S)
        instr, args = m.group(1).upper(), m.group(2).strip()
        if re.search(r"<<-?\s*[\"']?[A-Za-z_]", args) and instr in ("RUN", "COPY"):
            raise CheckError(f"Dockerfile:{no}: heredocs are not supported by this check")
        if instr == "FROM":
            flags, rest = split_flags(args)
            if flags:
                raise CheckError(f"Dockerfile:{no}: FROM flags {list(flags)} not supported")
            words = expand(rest, global_args).split()
            name = None
            if len(words) == 3 and words[1].lower() == "as":
                name = words[2]
            elif len(words) != 1:
                raise CheckError(f"Dockerfile:{no}: cannot parse FROM {rest}")
            stages.append(Stage(len(stages), words[0], name, no))
        elif not stages:
            if instr != "ARG":
                raise CheckError(f"Dockerfile:{no}: {instr} before the first FROM")
            k, _, v = args.partition("=")
            global_args[k.strip()] = v
        else:
            stages[-1].instrs.append((no, instr, args))
    return stages, global_args


# ---------------------------------------------------------------- build context
def dockerignore_patterns():
    for cand in (DOCKERFILE + ".dockerignore", os.path.join(REPO, ".dockerignore")):
        if os.path.exists(cand):
            pats = []
            with open(cand) as f:
                for line in f:
                    line = line.strip()
                    if not line or line.startswith("#"):
                        continue
                    neg = line.startswith("!")
                    p = line[1:].strip() if neg else line
                    p = os.path.normpath(p).lstrip("/")
                    if p == ".":
                        continue
                    pats.append((neg, re.compile(pattern_regex(p)), line))
            return cand, pats
    return None, []


def pattern_regex(p):
    """moby/patternmatcher's translation (Go filepath.Match plus **)."""
    r, i = "^", 0
    while i < len(p):
        c = p[i]
        if c == "*":
            if p[i + 1: i + 2] == "*":
                i += 2
                if p[i: i + 1] == "/":
                    i += 1
                r += ".*" if i >= len(p) else "(.*/)?"
                continue
            r += "[^/]*"
        elif c == "?":
            r += "[^/]"
        elif c == "[":
            j = p.find("]", i + 1)
            if j < 0:
                r += re.escape(c)
            else:
                cls = p[i + 1: j]
                r += "[" + ("^" + cls[1:] if cls.startswith("^") else cls) + "]"
                i = j
        elif c == "\\" and i + 1 < len(p):
            i += 1
            r += re.escape(p[i])
        else:
            r += re.escape(c)
        i += 1
    return r + "$"


def ignored(rel, pats):
    """Last matching pattern wins; a pattern also matches everything under a matched folder."""
    parts = rel.split("/")
    prefixes = ["/".join(parts[: k + 1]) for k in range(len(parts))]
    result = False
    for neg, rx, _ in pats:
        if any(rx.match(pfx) for pfx in prefixes):
            result = not neg
    return result


def context_files():
    """Relative paths (files, symlinks, folders) the build context holds after the filter."""
    src, pats = dockerignore_patterns()
    has_neg = any(n for n, _, _ in pats)
    files = []
    for dirpath, dirnames, filenames in os.walk(REPO):
        reld = os.path.relpath(dirpath, REPO)
        reld = "" if reld == "." else reld
        keep = []
        for d in sorted(dirnames):
            rel = f"{reld}/{d}" if reld else d
            full = os.path.join(dirpath, d)
            if os.path.islink(full):
                filenames.append(d)
            elif not ignored(rel, pats):
                files.append(rel)
                keep.append(d)
            elif has_neg:
                keep.append(d)  # an exception may re-include something below
        dirnames[:] = keep
        for fn in sorted(filenames):
            rel = f"{reld}/{fn}" if reld else fn
            if not ignored(rel, pats):
                files.append(rel)
    return src, pats, sorted(set(files))


# ---------------------------------------------------------------- base images
CACHE = os.path.join(WORK, "cache")
BASE_TAR = os.path.join(CACHE, "debian-bookworm-minbase.tar")

APT_CONF = {
    # What the official debian images carry (debuerreotype's minimizing config).
    "etc/apt/apt.conf.d/docker-clean": 'Dir::Cache::pkgcache "";\nDir::Cache::srcpkgcache "";\n',
    "etc/apt/apt.conf.d/docker-gzip-indexes": 'Acquire::GzipIndexes "true";\n',
    "etc/apt/apt.conf.d/docker-no-languages": 'Acquire::Languages "none";\n',
    "etc/apt/apt.conf.d/docker-autoremove-suggests": 'Apt::AutoRemove::SuggestsImportant "false";\n',
    "etc/dpkg/dpkg.cfg.d/docker-apt-speedup": "force-unsafe-io\n",
}
SLIM_EXCLUDES = """# debian:*-slim (debuerreotype-slimify)
path-exclude /usr/share/doc/*
path-include /usr/share/doc/*/copyright
path-exclude /usr/share/groff/*
path-exclude /usr/share/info/*
path-exclude /usr/share/linda/*
path-exclude /usr/share/lintian/overrides/*
path-exclude /usr/share/locale/*
path-exclude /usr/share/man/*
"""


def ensure_base_tar():
    if os.path.exists(BASE_TAR) and not ARGS.fresh_base:
        return
    os.makedirs(CACHE, exist_ok=True)
    tmp = os.path.join(CACHE, "debootstrap-root")
    shutil.rmtree(tmp, ignore_errors=True)
    log(f"debootstrap --variant=minbase bookworm ({MIRROR}); cached in {BASE_TAR}")
    with open(os.path.join(CACHE, "debootstrap.log"), "wb") as out:
        rc = subprocess.call(["nice", "-n", "15", "debootstrap", "--variant=minbase", "bookworm", tmp, MIRROR],
                             stdout=out, stderr=subprocess.STDOUT)
    if rc != 0:
        raise CheckError(f"debootstrap failed ({rc}); see {CACHE}/debootstrap.log")
    sh(["tar", "-C", tmp, "--numeric-owner", "-cpf", BASE_TAR + ".part", "."])
    os.replace(BASE_TAR + ".part", BASE_TAR)
    sh(["rm", "-rf", "--one-file-system", tmp])


def base_key(image):
    st = os.stat(BASE_TAR)
    return sha(f"base {image} {BASE_VERSION} {st.st_size} {st.st_mtime_ns}")


def make_base(image, root):
    """A root like the official image `image` (debian:12, debian:12-slim, bookworm aliases)."""
    sh(["tar", "-C", root, "--numeric-owner", "-xpf", BASE_TAR])
    w = lambda rel, text: open(os.path.join(root, rel), "w").write(text)
    for rel, text in APT_CONF.items():
        w(rel, text)
    if os.path.exists(os.path.join(root, "etc/apt/sources.list")):
        os.remove(os.path.join(root, "etc/apt/sources.list"))
    w("etc/apt/sources.list.d/debian.sources",
      f"Types: deb\nURIs: {MIRROR}\nSuites: bookworm bookworm-updates\nComponents: main\n"
      "Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg\n\n"
      f"Types: deb\nURIs: {SECURITY}\nSuites: bookworm-security\nComponents: main\n"
      "Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg\n")
    # Sandbox only: this machine's mirror may serve a snapshot whose Release files are past
    # Valid-Until; the host's apt is configured the same way.
    dump = subprocess.run(["apt-config", "dump"], capture_output=True, text=True).stdout
    if 'Acquire::Check-Valid-Until "false"' in dump:
        w("etc/apt/apt.conf.d/99docker-check-sandbox", 'Acquire::Check-Valid-Until "false";\n')
    for d in ("var/lib/apt/lists", "var/cache/apt/archives"):
        sh(["find", os.path.join(root, d), "-mindepth", "1", "-maxdepth", "1", "-type", "f", "-delete"])
    w("etc/resolv.conf", "")
    w("etc/hostname", "")
    if image.endswith("-slim"):
        w("etc/dpkg/dpkg.cfg.d/docker", SLIM_EXCLUDES)
        for d in ("usr/share/groff", "usr/share/info", "usr/share/linda", "usr/share/locale", "usr/share/man"):
            if os.path.isdir(os.path.join(root, d)):
                sh(["find", os.path.join(root, d), "-mindepth", "1", "-delete"])
        doc = os.path.join(root, "usr/share/doc")
        sh(["find", doc, "-mindepth", "1", "!", "-name", "copyright", "!", "-type", "d", "-delete"])
        sh(["find", doc, "-mindepth", "1", "-type", "d", "-empty", "-delete"])


BASES = {"debian:12", "debian:12-slim", "debian:bookworm", "debian:bookworm-slim"}
BASE_CONFIG = {"env": {"PATH": "/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin"},
               "cmd": ["bash"], "entrypoint": None, "user": "", "workdir": "/", "stopsignal": None,
               "shell": ["/bin/sh", "-c"]}


TRASH = os.path.join(WORK, "trash")
DELETERS = []


def discard(path):
    """Moves path aside and deletes it in the background at idle I/O priority (a 2 GB root takes
    minutes on a busy disk); main() waits for the deletions at the end."""
    if not os.path.lexists(path):
        return
    os.makedirs(TRASH, exist_ok=True)
    dest = os.path.join(TRASH, f"{time.time_ns()}-{os.path.basename(path)}")
    os.rename(path, dest)
    DELETERS.append(subprocess.Popen(["ionice", "-c3", "nice", "-n", "19", "rm", "-rf", "--one-file-system", dest]))


def sha(*parts):
    h = hashlib.sha256()
    for p in parts:
        h.update(p.encode() if isinstance(p, str) else p)
        h.update(b"\0")
    return h.hexdigest()


# ---------------------------------------------------------------- the build
class Builder:
    def __init__(self, stages, global_args):
        self.stages, self.global_args = stages, global_args
        self.by_name = {s.name: s for s in stages if s.name}
        self.done = {}  # stage index -> (root, config, final key)
        self.layers = os.path.join(WORK, "layers")
        self.used_layers = set()
        self.ctx_src, self.ctx_pats, self.ctx = context_files()
        self.ctx_set = set(self.ctx)
        os.makedirs(self.layers, exist_ok=True)
        os.makedirs(os.path.join(WORK, "logs"), exist_ok=True)

    def stage_ref(self, ref):
        if ref in self.by_name:
            return self.by_name[ref]
        if ref.isdigit() and int(ref) < len(self.stages):
            return self.stages[int(ref)]
        return None

    def deps(self, st):
        out = []
        if self.stage_ref(st.base):
            out.append(self.stage_ref(st.base))
        for _, instr, args in st.instrs:
            if instr == "COPY":
                flags, _ = split_flags(args)
                if "from" in flags:
                    ref = self.stage_ref(flags["from"])
                    if not ref:
                        raise CheckError(f"COPY --from={flags['from']}: only earlier stages are supported")
                    out.append(ref)
        return out

    def build(self, target):
        for d in self.deps(target):
            if d.index not in self.done:
                self.build(d)
        self.build_stage(target, target is self.stages[-1])
        return self.done[target.index]

    # A COPY source -> the context-relative paths it names ("." for all), after globbing.
    def context_sources(self, src):
        src = os.path.normpath(src.lstrip("/")) if src not in (".", "./") else "."
        if src == ".":
            return ["."]
        if any(c in src for c in "*?["):
            rx = re.compile(pattern_regex(src))
            hits = [f for f in self.ctx if rx.match(f)]
        else:
            hits = [src] if src in self.ctx_set else []
        if not hits:
            raise CheckError(f"COPY {src}: not in the build context (missing, or excluded by {self.ctx_src})")
        return hits

    def context_digest(self, rels):
        h = hashlib.sha256()
        for rel in rels:
            for f in self.ctx:
                if rel == "." or f == rel or f.startswith(rel + "/"):
                    full = os.path.join(REPO, f)
                    st = os.lstat(full)
                    h.update(f"{f}\0{stat.S_IMODE(st.st_mode):o}\0".encode())
                    if stat.S_ISLNK(st.st_mode):
                        h.update(os.readlink(full).encode())
                    elif stat.S_ISREG(st.st_mode):
                        with open(full, "rb") as fh:
                            h.update(hashlib.sha256(fh.read()).digest())
        return h.hexdigest()

    def build_stage(self, st, is_target):
        label = f"stage {st.label}"
        root = os.path.join(WORK, "stages", f"{st.index}-{st.label}", "rootfs")
        parent = self.stage_ref(st.base)
        if parent:
            proot, pcfg, key = self.done[parent.index]
            cfg = json.loads(json.dumps(pcfg))
        elif st.base in BASES:
            ensure_base_tar()
            cfg = json.loads(json.dumps(BASE_CONFIG))
            key = base_key(st.base)
        else:
            raise CheckError(f"FROM {st.base}: only {sorted(BASES)} or an earlier stage are supported")
        args = {}  # ARG values in scope
        # Pass 1: the cache key after every instruction.
        keys, k = [], key
        for no, instr, raw in st.instrs:
            extra = ""
            if instr == "COPY":
                flags, rest = split_flags(raw)
                words = json_form(rest) or rest.split()
                if "from" in flags:
                    extra = self.done[self.stage_ref(flags["from"]).index][2]
                else:
                    srcs = [s for w in words[:-1] for s in self.context_sources(expand(w, {**cfg["env"], **args}))]
                    extra = self.context_digest(srcs)
            k = sha(k, instr, raw, extra)
            keys.append(k)
        final = keys[-1] if keys else key
        # A finished intermediate stage's root is only read afterwards (COPY --from): when it was
        # finished with the same key it is used as it is. The target's root is changed by the checks.
        marker = os.path.join(os.path.dirname(root), "finished-key")
        reuse = not is_target and not ARGS.no_cache and os.path.exists(marker) and open(marker).read() == final
        start = len(keys) if reuse else 0
        if not ARGS.no_cache and not reuse:
            for i in range(len(keys) - 1, -1, -1):
                if st.instrs[i][1] == "RUN" and os.path.exists(self.layer(keys[i])):
                    start = i + 1
                    break
        if reuse:
            log(f"{label}: all {len(keys)} instructions cached, its root from the last run reused")
            for k in keys:
                if os.path.exists(self.layer(k)):
                    self.used_layers.add(k)
        else:
            discard(os.path.dirname(root))
            os.makedirs(root)
            if start:
                log(f"{label}: instructions 1-{start} from the layer cache")
                sh(["tar", "-C", root, "--numeric-owner", "-xpf", self.layer(keys[start - 1])])
                self.used_layers.add(keys[start - 1])
            elif parent:
                log(f"{label}: FROM {st.base} (copy of that stage's root)")
                sh(["cp", "-a", proot + "/.", root])
            else:
                slim = ", slimmed" if st.base.endswith("-slim") else ""
                log(f"{label}: FROM {st.base} (debootstrap'd bookworm minbase{slim})")
                make_base(st.base, root)
        n = len(st.instrs)
        for i, (no, instr, raw) in enumerate(st.instrs):
            apply_fs = i >= start
            scope = {**args, **cfg["env"]}
            where = f"Dockerfile:{no}"
            if instr == "ENV":
                cfg["env"].update(self.parse_env(raw, scope, where))
            elif instr == "ARG":
                name, eq, default = raw.partition("=")
                name = name.strip()
                val = self.global_args.get(name, "") if not eq else expand(default, scope)
                args[name] = val
            elif instr == "WORKDIR":
                wd = expand(raw, scope)
                wd = os.path.normpath(os.path.join(cfg["workdir"], wd))
                cfg["workdir"] = wd
                if apply_fs:
                    uid, gid, _, _ = resolve_user(root, cfg["user"])  # BuildKit: new dirs get USER's ids
                    mkdirs(root, wd, uid, gid)
            elif instr == "USER":
                cfg["user"] = expand(raw, scope)
            elif instr == "SHELL":
                cfg["shell"] = json_form(raw) or self.fail(where, "SHELL needs the JSON form")
            elif instr in ("ENTRYPOINT", "CMD"):
                form = json_form(raw)
                cmd = form if form is not None else cfg["shell"] + [raw]
                if instr == "ENTRYPOINT":
                    cfg["entrypoint"], cfg["cmd"] = cmd, None  # ENTRYPOINT resets an inherited CMD
                else:
                    cfg["cmd"] = cmd
            elif instr == "STOPSIGNAL":
                cfg["stopsignal"] = expand(raw, scope)
            elif instr in ("LABEL", "EXPOSE", "VOLUME", "MAINTAINER", "HEALTHCHECK"):
                pass
            elif instr == "COPY":
                if apply_fs:
                    log(f"{label} [{i + 1}/{n}] COPY {raw}")
                    self.copy(root, cfg, raw, scope, where)
            elif instr == "RUN":
                if apply_fs:
                    self.run(st, root, cfg, args, raw, i, n, where)
                    self.save_layer(root, keys[i])
            else:
                raise CheckError(f"{where}: {instr} is not supported by this check")
        if not is_target and not ARGS.no_cache:
            with open(marker, "w") as f:
                f.write(final)
        self.done[st.index] = (root, cfg, final)

    @staticmethod
    def fail(where, msg):
        raise CheckError(f"{where}: {msg}")

    def layer(self, key):
        return os.path.join(self.layers, key + ".tar")

    def save_layer(self, root, key):
        if ARGS.no_cache:
            return
        log("  saving the layer")
        sh(["tar", "-C", root, "--numeric-owner", "-cpf", self.layer(key) + ".part", "."])
        os.replace(self.layer(key) + ".part", self.layer(key))
        self.used_layers.add(key)

    def prune_layers(self):
        for f in os.listdir(self.layers):
            if f.endswith(".tar") and f[:-4] not in self.used_layers:
                os.remove(os.path.join(self.layers, f))

    @staticmethod
    def parse_env(raw, scope, where):
        out = {}
        first = raw.split(None, 1)
        if first and "=" not in first[0]:  # legacy form: ENV KEY value with spaces
            out[first[0]] = expand(first[1] if len(first) > 1 else "", scope)
            return out
        for tok in shlex.split(raw, posix=True):
            if "=" not in tok:
                raise CheckError(f"{where}: ENV '{tok}' has no '='")
            k, v = tok.split("=", 1)
            out[k] = expand(v, scope)
        return out

    def copy(self, root, cfg, raw, scope, where):
        flags, rest = split_flags(raw)
        unknown = set(flags) - {"from", "chown", "chmod", "link"}
        if unknown:
            raise CheckError(f"{where}: COPY flags {sorted(unknown)} not supported")
        words = [expand(w, scope) for w in (json_form(rest) or rest.split())]
        if len(words) < 2:
            raise CheckError(f"{where}: COPY needs a source and a destination")
        srcs, dest = words[:-1], words[-1]
        uid, gid = 0, 0
        if "chown" in flags:
            uid, gid, _, _ = resolve_user(root, flags["chown"])
        mode = int(flags["chmod"], 8) if "chmod" in flags else None
        dest_abs = os.path.normpath(dest if dest.startswith("/") else os.path.join(cfg["workdir"], dest))
        items = []  # (host source path, name, is_dir)
        if "from" in flags:
            sroot = self.done[self.stage_ref(flags["from"]).index][0]
            for s in srcs:
                host = in_root(sroot, s)
                if not os.path.lexists(host):
                    raise CheckError(f"{where}: COPY --from={flags['from']} {s}: not found in that stage")
                items.append((host, os.path.basename(s.rstrip("/")), os.path.isdir(host)))
        else:
            for s in srcs:
                for rel in self.context_sources(s):
                    host = os.path.join(REPO, rel) if rel != "." else REPO
                    items.append((host, os.path.basename(rel), os.path.isdir(host) and not os.path.islink(host)))
        as_dir = dest.endswith("/") or len(items) > 1 or any(d for _, _, d in items) \
            or os.path.isdir(in_root(root, dest_abs))
        if len(srcs) > 1 and not dest.endswith("/"):
            raise CheckError(f"{where}: COPY with several sources needs a destination ending in /")
        if as_dir:
            mkdirs(root, dest_abs)
        else:
            mkdirs(root, os.path.dirname(dest_abs))
        for host, name, is_dir in items:
            if is_dir:
                target = in_root(root, dest_abs)
                if "from" in flags:
                    self.copy_tree(host, target, None, uid, gid, mode)
                else:
                    rel0 = os.path.relpath(host, REPO)
                    self.copy_tree(host, target, "" if rel0 == "." else rel0, uid, gid, mode)
            else:
                target = os.path.join(in_root(root, dest_abs), name) if as_dir else in_root(root, dest_abs)
                self.copy_one(host, target, uid, gid, mode)

    def copy_tree(self, src, dst, ctx_rel, uid, gid, mode):
        """Contents of src into dst; ctx_rel (context-relative path of src) filters by the context."""
        for dirpath, dirnames, filenames in os.walk(src):
            reld = os.path.relpath(dirpath, src)
            reld = "" if reld == "." else reld
            keep = []
            for d in sorted(dirnames):
                rel = os.path.join(reld, d) if reld else d
                full = os.path.join(dirpath, d)
                if ctx_rel is not None and os.path.join(ctx_rel, rel).lstrip("/") not in self.ctx_set:
                    continue
                if os.path.islink(full):
                    self.copy_one(full, os.path.join(dst, rel), uid, gid, mode)
                    continue
                t = os.path.join(dst, rel)
                if not os.path.isdir(t):
                    os.mkdir(t)
                st = os.stat(full)
                os.chmod(t, mode if mode is not None else stat.S_IMODE(st.st_mode))
                os.chown(t, uid, gid)
                keep.append(d)
            dirnames[:] = keep
            for fn in filenames:
                rel = os.path.join(reld, fn) if reld else fn
                if ctx_rel is not None and os.path.join(ctx_rel, rel).lstrip("/") not in self.ctx_set:
                    continue
                self.copy_one(os.path.join(dirpath, fn), os.path.join(dst, rel), uid, gid, mode)

    @staticmethod
    def copy_one(src, dst, uid, gid, mode):
        if os.path.lexists(dst) and not os.path.isdir(dst):
            os.remove(dst)
        if os.path.islink(src):
            os.symlink(os.readlink(src), dst)
            os.lchown(dst, uid, gid)
            return
        shutil.copy2(src, dst)
        os.chown(dst, uid, gid)
        if mode is not None:
            os.chmod(dst, mode)

    def run(self, st, root, cfg, args, raw, i, n, where):
        form = json_form(raw)
        if raw.startswith("--"):
            raise CheckError(f"{where}: RUN flags are not supported")
        argv = form if form is not None else cfg["shell"] + [raw]
        _, _, _, home = resolve_user(root, cfg["user"])
        env = container_env({**args, **cfg["env"]}, home=home, hostname="buildkitsandbox")
        logpath = os.path.join(WORK, "logs", f"build-{st.label}-{i + 1:02d}.log")
        short = raw if len(raw) < 110 else raw[:107] + "..."
        log(f"stage {st.label} [{i + 1}/{n}] RUN {short}")
        log(f"  (cwd {cfg['workdir']}, user {cfg['user'] or 'root'}, nice 15, {ARGS.jobs} CPUs; log {logpath})")
        t = time.monotonic()
        proc = spawn(root, argv, env, cfg["workdir"], cfg["user"], "buildkitsandbox", nice=True,
                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        rc = run_logged(proc, logpath)
        if rc != 0:
            raise CheckError(f"{where}: RUN exited {rc}; last lines of {logpath}:\n{tail(logpath)}")
        log(f"  done in {time.monotonic() - t:.0f}s")


# ---------------------------------------------------------------- runtime checks
RESULTS = []


def check(name, ok, detail=""):
    RESULTS.append((name, ok, detail))
    log(f"{'PASS' if ok else 'FAIL'}: {name}{(' - ' + detail) if detail else ''}")
    return ok


def elf_files(root, dirs=("/usr/local/bin", "/usr/local/sbin", "/usr/local/lib")):
    out = []
    for d in dirs:
        host = in_root(root, d)
        for dirpath, _, files in os.walk(host):
            for fn in files:
                p = os.path.join(dirpath, fn)
                if os.path.isfile(p) and not os.path.islink(p):
                    with open(p, "rb") as f:
                        if f.read(4) == b"\x7fELF":
                            out.append("/" + os.path.relpath(p, root))
    return sorted(out)


def run_in(root, cfg, argv, user=None, env_extra=(), hostname="check", timeout=60, binds=(), shm=None):
    _, _, _, home = resolve_user(root, user if user is not None else cfg["user"])
    env = container_env(cfg["env"], env_extra, home=home, hostname=hostname)
    p = spawn(root, argv, env, cfg["workdir"], user if user is not None else cfg["user"], hostname,
              binds=binds, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, shm=shm)
    try:
        out, _ = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        p.kill()
        out, _ = p.communicate()
        return -1, out.decode(errors="replace")
    return p.returncode, out.decode(errors="replace")


def parse_duration(s, default):
    if s is None:
        return default
    if isinstance(s, (int, float)):
        return float(s)
    total = 0.0
    for num, unit in re.findall(r"([\d.]+)(ms|us|h|m|s)", str(s)):
        total += float(num) * {"h": 3600, "m": 60, "s": 1, "ms": 1e-3, "us": 1e-6}[unit]
    return total or default


def as_list(v):
    if v is None:
        return None
    return shlex.split(v) if isinstance(v, str) else [str(x) for x in v]


def env_list(v):
    if not v:
        return {}
    if isinstance(v, dict):
        return {k: "" if x is None else str(x) for k, x in v.items()}
    return dict(x.split("=", 1) if "=" in x else (x, os.environ.get(x, "")) for x in v)


def dpkg_installed(status_text):
    out = set()
    for para in status_text.split("\n\n"):
        pkg = re.search(r"^Package: (\S+)", para, re.M)
        st = re.search(r"^Status: (.*)$", para, re.M)
        if pkg and st and st.group(1).endswith("installed") and "not-installed" not in st.group(1):
            out.add(pkg.group(1))
    return out


def base_packages():
    text = subprocess.run(["tar", "-xOf", BASE_TAR, "./var/lib/dpkg/status"], capture_output=True,
                          text=True, check=True).stdout
    return dpkg_installed(text)


def manual_packages(root):
    with open(os.path.join(root, "var/lib/dpkg/status")) as f:
        installed = dpkg_installed(f.read())
    auto = set()
    try:
        with open(os.path.join(root, "var/lib/apt/extended_states")) as f:
            for para in f.read().split("\n\n"):
                pkg = re.search(r"^Package: (\S+)", para, re.M)
                if pkg and re.search(r"^Auto-Installed: 1", para, re.M):
                    auto.add(pkg.group(1))
    except FileNotFoundError:
        pass
    return installed - auto


def file_owners(root):
    owners = {}
    info = os.path.join(root, "var/lib/dpkg/info")
    for fn in os.listdir(info):
        if fn.endswith(".list"):
            pkg = fn[:-5].split(":")[0]
            with open(os.path.join(info, fn)) as f:
                for line in f:
                    owners.setdefault(line.rstrip("\n"), set()).add(pkg)
    return owners


def runtime_checks(root, cfg, stages):
    log(f"runtime image: USER {cfg['user'] or 'root'}, WORKDIR {cfg['workdir']}, "
        f"ENTRYPOINT {cfg['entrypoint']}, CMD {cfg['cmd']}, STOPSIGNAL {cfg['stopsignal']}")
    log("runtime env: " + " ".join(f"{k}={v}" for k, v in cfg["env"].items()))

    # 1. Shared libraries.
    elves = elf_files(root)
    check("the image ships executables in /usr/local", bool(elves), ", ".join(elves))
    libs = set()
    for exe in elves:
        rc, out = run_in(root, cfg, ["ldd", exe], user="0")
        missing = [l.strip() for l in out.splitlines() if "not found" in l]
        check(f"ldd {exe}: no library 'not found'", rc == 0 and not missing,
              "; ".join(missing) or f"{len(out.splitlines())} libraries")
        libs.update(re.findall(r"=> (/\S+)", out))
    # Which packages those libraries come from, against what the Dockerfile installed by name.
    owners = file_owners(root)
    needed = set()
    for lib in libs:
        real = "/" + os.path.relpath(os.path.realpath(in_root(root, lib)), root)
        for cand in {lib, real}:
            for c in (cand, cand[4:] if cand.startswith("/usr/") else "/usr" + cand):
                needed.update(owners.get(c, ()))
    named = manual_packages(root) - base_packages()
    log(f"packages providing the linked libraries: {' '.join(sorted(needed))}")
    unused = sorted(named - needed)
    if unused:
        log(f"NOTE: installed by name but providing no linked library: {' '.join(unused)}")

    # 2. --help of both executables as the image's user.
    for exe in ("cipher-server", "cipher"):
        rc, out = run_in(root, cfg, [exe, "--help"])
        check(f"{exe} --help as {cfg['user'] or 'root'} exits 0", rc == 0 and "Usage" in out,
              out.strip().splitlines()[0] if out.strip() else "(no output)")

    # 3. compose.yaml: the real compose parser when one is installed (needs no engine).
    for tool in (["docker", "compose"], ["docker-compose"]):
        if shutil.which(tool[0]) and subprocess.run(tool + ["version"], capture_output=True).returncode == 0:
            r = subprocess.run(tool + ["-f", COMPOSE, "config", "-q"], capture_output=True, text=True)
            check(f"{' '.join(tool)} config accepts compose.yaml", r.returncode == 0, r.stderr.strip()[-300:])
            break
    else:
        log("no docker compose / docker-compose installed: compose.yaml read with PyYAML only")
    with open(COMPOSE) as f:
        compose = yaml.safe_load(f)
    cdir = os.path.dirname(COMPOSE)
    services = compose.get("services") or {}
    # Keys this check honours, or that do not change what runs (init: tini forwards the signal;
    # restart, pull_policy, container_name). Anything else (networks, ipc, ports, ...) fails.
    known_keys = {"working_dir", "entrypoint", "command", "user", "environment", "volumes",
                  "depends_on", "build", "image", "init", "restart", "stop_grace_period",
                  "stop_signal", "pull_policy", "container_name", "hostname"}
    builders = {n: s for n, s in services.items() if s.get("build")}
    check("compose.yaml: exactly one service builds the image", len(builders) == 1, ", ".join(builders))
    bname, bsvc = next(iter(builders.items()))
    build = bsvc["build"] if isinstance(bsvc["build"], dict) else {"context": bsvc["build"]}
    ctx = os.path.normpath(os.path.join(cdir, build.get("context", ".")))
    dfile = os.path.normpath(os.path.join(ctx, build.get("dockerfile", "Dockerfile")))
    check("compose.yaml: build context is the repository root", ctx == os.path.normpath(REPO), ctx)
    check("compose.yaml: build dockerfile is docker/Dockerfile", dfile == os.path.normpath(DOCKERFILE), dfile)
    check("compose.yaml: no build target, or the last stage", build.get("target") in (None, stages[-1].name),
          str(build.get("target")))
    image = bsvc.get("image")
    for n, s in services.items():
        extra = set(s) - known_keys
        check(f"compose.yaml: service {n} uses only keys this check understands", not extra, ", ".join(sorted(extra)))
        check(f"compose.yaml: service {n} runs the built image", s.get("build") is not None or s.get("image") == image,
              str(s.get("image")))

    depended = {d for s in services.values() for d in (s.get("depends_on") or [])}
    daemons = [n for n in services if n in depended]
    oneshots = [n for n in services if n not in depended]
    log(f"compose: long-running {daemons}, one-shot {oneshots}")

    def service_proc(name, svc):
        ep = as_list(svc.get("entrypoint"))
        cmd = as_list(svc.get("command"))
        if ep is not None:
            argv = ep + (cmd or [])
        else:
            argv = (cfg["entrypoint"] or []) + (cmd if cmd is not None else (cfg["cmd"] or []))
        user = str(svc["user"]) if svc.get("user") is not None else cfg["user"]
        binds = []
        for v in svc.get("volumes") or []:
            if isinstance(v, dict):
                src, dst = v.get("source"), v.get("target")
            else:
                src, dst = v.split(":")[0], v.split(":")[1]
            if not (src.startswith(".") or src.startswith("/")):
                raise CheckError(f"service {name}: named volume {src} not supported")
            host = os.path.join(WORK, "volumes", name, os.path.normpath(src).strip("./").replace("/", "_") or "root")
            shutil.rmtree(host, ignore_errors=True)
            os.makedirs(host)
            log(f"service {name}: volume {src}:{dst} -> {host} (instead of {os.path.normpath(os.path.join(cdir, src))})")
            binds.append((host, dst))
        wd = svc.get("working_dir") or cfg["workdir"]
        _, _, _, home = resolve_user(root, user)
        host = str(svc.get("hostname") or name)
        env = container_env(cfg["env"], env_list(svc.get("environment")), home=home, hostname=host)
        # init: true puts tini in as PID 1, which passes signals on: the same as signalling the
        # process directly. Without it the process is PID 1 (signals it has no handler for are lost).
        return argv, user, binds, wd, env, host, not svc.get("init")

    # One private network namespace for every service: loopback with multicast (Fast DDS's
    # discovery), nothing else; other DDS participants on this machine cannot interfere. A private
    # mount namespace for this process too, for the shared /dev/shm of the last scenario.
    unshare(CLONE_NEWNET | CLONE_NEWNS)
    mount(None, "/", None, MS_REC | MS_PRIVATE)
    sh(["ip", "link", "set", "lo", "up"])
    sh(["ip", "link", "set", "lo", "multicast", "on"])
    sh(["ip", "route", "add", "224.0.0.0/4", "dev", "lo"])
    log("network: one private network namespace (loopback only) shared by all services, like "
        "`network_mode: host` on a host of their own; each service has its own mount/IPC namespace and "
        "/dev/shm like a container, all in the same runtime root")

    started = []
    try:
        for name in daemons:
            argv, user, binds, wd, env, host, pid1 = service_proc(name, services[name])
            logpath = os.path.join(WORK, "logs", f"service-{name}.log")
            log(f"service {name}: start {argv} as {user or 'root'} in {wd} (log {logpath})")
            out = open(logpath, "wb")
            p = spawn(root, argv, env, wd, user, host, pid1=pid1, binds=binds, stdout=out, stderr=subprocess.STDOUT)
            started.append((name, p, logpath))
            time.sleep(1.0)
            check(f"service {name} is running", p.poll() is None,
                  "" if p.poll() is None else f"exited {p.returncode}: {tail(logpath, 20)}")
            try:
                with open(f"/proc/{pid1_pid(p) if pid1 else p.pid}/status") as f:
                    uid_line = next(l for l in f if l.startswith("Uid:"))
                want = resolve_user(root, user)[0]
                check(f"service {name} runs as uid {want}{' (PID 1, no init)' if pid1 else ' (under init)'}",
                      int(uid_line.split()[1]) == want, uid_line.strip())
            except (OSError, StopIteration):
                pass
        for name in oneshots:
            argv, user, binds, wd, env, host, pid1 = service_proc(name, services[name])
            logpath = os.path.join(WORK, "logs", f"service-{name}.log")
            log(f"service {name}: run {argv} as {user or 'root'} in {wd}")
            t = time.monotonic()
            with open(logpath, "wb") as out:
                p = spawn(root, argv, env, wd, user, host, pid1=pid1, binds=binds, stdout=out, stderr=subprocess.STDOUT)
                try:
                    rc = p.wait(timeout=180)
                except subprocess.TimeoutExpired:
                    p.kill()
                    rc = p.wait()
            text = tail(logpath, 200)
            sys.stdout.write("".join(f"    | {l}\n" for l in text.splitlines()[-16:]))
            check(f"service {name} exits 0", rc == 0, f"exit {rc} after {time.monotonic() - t:.1f}s")
            check(f"service {name} reports a solved plan", re.search(r"^status: solved$", text, re.M) is not None)
            # The plan file it wrote, through its volume.
            outs = [argv[k + 1] for k, a in enumerate(argv[:-1]) if a in ("-o", "--output")]
            for path in outs:
                host = None
                for src, dst in binds:
                    if path.startswith(dst.rstrip("/") + "/"):
                        host = os.path.join(src, os.path.relpath(path, dst))
                ok = host is not None and os.path.exists(host)
                check(f"service {name} wrote {path} into its volume", ok, host or "not under a volume")
                if ok:
                    with open(host) as f:
                        plan = yaml.safe_load(f)
                    check(f"{path}: status solved", isinstance(plan, dict) and plan.get("status") == "solved",
                          str(plan.get("status") if isinstance(plan, dict) else plan))
                    # The instance is the first .yaml argument that is not an output.
                    inst = next((a for a in argv[1:] if a.endswith((".yaml", ".yml")) and a not in outs), None)
                    if inst:
                        rc, out = run_in(root, dict(cfg, workdir=wd), ["cipher", "validate", inst, path],
                                         user=cfg["user"], binds=binds)
                        check(f"cipher validate {inst} {path} (as {cfg['user'] or 'root'})", rc == 0,
                              out.strip().splitlines()[-1] if out.strip() else f"exit {rc}")
            svgs = [argv[k + 1] for k, a in enumerate(argv[:-1]) if a == "--svg"]
            for path in svgs:
                host = next((os.path.join(src, os.path.relpath(path, dst)) for src, dst in binds
                             if path.startswith(dst.rstrip("/") + "/")), None)
                ok = host is not None and os.path.exists(host) and os.path.getsize(host) > 0
                check(f"service {name} wrote {path}", ok, host or "")
    finally:
        for name, p, logpath in reversed(started):
            svc = services[name]
            signame = svc.get("stop_signal") or cfg["stopsignal"] or "SIGTERM"
            sig = getattr(signal, signame if signame.startswith("SIG") else "SIG" + signame)
            grace = parse_duration(svc.get("stop_grace_period"), 10.0)
            if p.poll() is not None:
                check(f"service {name} still running at the end", False, f"exited {p.returncode}")
                continue
            t = time.monotonic()
            p.send_signal(sig)
            try:
                rc = p.wait(timeout=grace)
            except subprocess.TimeoutExpired:
                p.kill()
                rc = p.wait()
                check(f"service {name} stops within stop_grace_period {grace:.0f}s on {signame}", False, "SIGKILLed")
                continue
            sys.stdout.write("".join(f"    | {l}\n" for l in tail(logpath, 4).splitlines()))
            check(f"service {name} exits 0 on {signame} within {grace:.0f}s", rc == 0,
                  f"exit {rc} after {time.monotonic() - t:.1f}s")

    image_defaults(root, cfg)


def image_defaults(root, cfg):
    """`docker run` of the image as it is (ENTRYPOINT, no arguments: the default SHM+UDP profile)
    with a client beside it sharing /dev/shm and the network (README: --ipc=host --network=host),
    /dev/shm of Docker's default 64 MB."""
    shm = os.path.join(WORK, "run", "shm-shared")
    os.makedirs(shm, exist_ok=True)
    mount("shm", shm, "tmpfs", MS_NOSUID | MS_NODEV, "size=64m,mode=1777")
    argv = (cfg["entrypoint"] or []) + (cfg["cmd"] or [])
    logpath = os.path.join(WORK, "logs", "image-defaults-server.log")
    log(f"image defaults: start {argv} as {cfg['user'] or 'root'} and PID 1 (docker run without --init), "
        "/dev/shm shared with the client (64 MB)")
    _, _, _, home = resolve_user(root, cfg["user"])
    with open(logpath, "wb") as out:
        p = spawn(root, argv, container_env(cfg["env"], home=home, hostname="server"), cfg["workdir"],
                  cfg["user"], "server", stdout=out, stderr=subprocess.STDOUT, shm=shm, pid1=True)
    try:
        time.sleep(1.5)
        check("image defaults: the ENTRYPOINT alone starts a server", p.poll() is None,
              "" if p.poll() is None else tail(logpath, 20))
        nspid = ""
        try:
            with open(f"/proc/{pid1_pid(p)}/status") as f:
                nspid = next((l.split()[-1] for l in f if l.startswith("NSpid:")), "")
        except (OSError, TypeError):
            pass
        check("image defaults: the server is PID 1 in its PID namespace", nspid == "1", f"NSpid {nspid}")
        segs = sorted(os.listdir(shm))
        used = sum(os.path.getsize(os.path.join(shm, f)) for f in segs)
        check("image defaults: the server talks UDP only (no shared-memory segment in /dev/shm)",
              not any(f.startswith("fastrtps_") for f in segs), f"{len(segs)} files, {used >> 20} MB")
        plan = "/tmp/docker-check-plan.yaml"
        rc, out = run_in(root, cfg, ["cipher", "plan", "/usr/share/cipher/demo_instance.yaml", "--server-timeout",
                                     "30", "-q", "-o", plan], hostname="client", timeout=120, shm=shm)
        check("image defaults: `cipher plan` without transport flags through it is solved",
              rc == 0 and re.search(r"^status: solved$", out, re.M) is not None, f"exit {rc}")
        try:
            os.remove(in_root(root, plan))
        except OSError:
            pass
    finally:
        if p.poll() is None:
            t = time.monotonic()
            p.send_signal(signal.SIGTERM)
            try:
                rc = p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
                rc = p.wait()
            check("image defaults: the server (PID 1) exits 0 on SIGTERM from outside its namespace", rc == 0,
                  f"exit {rc} after {time.monotonic() - t:.1f}s")
        left = os.listdir(shm)
        log(f"image defaults: /dev/shm after the stop: {len(left)} files {left[:6]}")


def main():
    os.makedirs(os.path.join(WORK, "run"), exist_ok=True)
    with open(HOSTS, "w") as f:
        f.write("127.0.0.1\tlocalhost\n::1\tlocalhost ip6-localhost ip6-loopback\n")
    for old in os.listdir(TRASH) if os.path.isdir(TRASH) else []:  # left by an interrupted run
        DELETERS.append(subprocess.Popen(["ionice", "-c3", "nice", "-n", "19", "rm", "-rf", "--one-file-system",
                                          os.path.join(TRASH, old)]))
    stages, global_args = parse_dockerfile(DOCKERFILE)
    if not stages:
        raise CheckError("Dockerfile has no FROM")
    log(f"Dockerfile: {len(stages)} stages: " + ", ".join(f"{s.label} (FROM {s.base})" for s in stages))
    builder = Builder(stages, global_args)
    log(f"build context: {len(builder.ctx)} entries of {REPO} after {builder.ctx_src or 'no .dockerignore'}")
    leaked = [f for f in builder.ctx if re.match(r"(build[^/]*|\.git)(/|$)", f)]
    check("build context holds no build tree and no .git", not leaked, ", ".join(leaked[:5]))
    target = stages[-1]
    root, cfg, _ = builder.build(target)
    log(f"build finished; runtime root {root}")
    size = subprocess.run(["du", "-sh", "--one-file-system", root], capture_output=True, text=True).stdout.split()[0]
    log(f"runtime root size: {size}")
    builder.prune_layers()
    runtime_checks(root, cfg, stages)
    failed = [r for r in RESULTS if not r[1]]
    if any(d.poll() is None for d in DELETERS):
        log("waiting for the background deletion of old roots")
    for d in DELETERS:
        d.wait()
    print()
    print(f"docker_check: {len(RESULTS) - len(failed)} passed, {len(failed)} failed "
          f"({time.monotonic() - T0:.0f}s)")
    print("docker_check: server and client ran in the same runtime root, each in its own mount/IPC "
          "namespace, sharing one private loopback-only network namespace (host-network style); "
          "no real container isolation, no Docker bridge network, no image layers or registry.")
    return 1 if failed else 0


try:
    status = main()
except CheckError as e:
    print(f"docker_check: FAILED: {e}", file=sys.stderr)
    status = 1
finally:
    for d in DELETERS:
        d.wait()
sys.exit(status)
PY
}
main "$@"
