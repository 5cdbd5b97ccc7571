"""Where the presenter listens and what it prints for the room: loopback or not, the machine's
addresses, the app's URLs with the token, the token itself (made short enough to type)."""

from __future__ import annotations

import ipaddress
import re
import secrets
import shutil
import socket
import subprocess
from pathlib import Path

#: Addresses that mean "every interface".
EVERY_INTERFACE = ("", "0.0.0.0", "::", "*")
#: Letters and digits that cannot be mistaken for one another when read off a projector.
TOKEN_ALPHABET = "abcdefghjkmnpqrstuvwxyz23456789"


def make_token(groups: int = 3, size: int = 4) -> str:
    """A random token to type: ``groups`` groups of ``size`` characters of ``TOKEN_ALPHABET``
    joined by dashes, e.g. ``"k7pm-x3bq-ew9t"`` (3 x 4 characters: 59 bits).

    >>> token = make_token()
    >>> len(token), token.count("-"), set(token) <= set(TOKEN_ALPHABET + "-")
    (14, 2, True)
    """
    return "-".join("".join(secrets.choice(TOKEN_ALPHABET) for _ in range(size))
                    for _ in range(groups))


def is_loopback(ip: str) -> bool:
    """Whether ``ip`` only accepts connections from this machine.

    >>> is_loopback("127.0.0.1"), is_loopback("::1"), is_loopback("localhost")
    (True, True, True)
    >>> is_loopback("0.0.0.0"), is_loopback("192.168.1.20")
    (False, False)
    """
    if ip == "localhost":
        return True
    try:
        return ipaddress.ip_address(ip).is_loopback
    except ValueError:  # a host name: whatever it resolves to may be reachable
        return False


def token_option(voila_args: list[str]) -> tuple[str | None, list[str]]:
    """The token given in Voila's options (``--token=X``, ``--token X``, ``--Voila.token=X``), if
    any, and the options without it (the token is passed once, by
    :func:`presenter.launch.voila_argv`). Voila's bare ``--token`` flag (make one up) is
    dropped: a token is made here when none is given.

    >>> token_option(["--token=s3cret", "--theme=dark"])
    ('s3cret', ['--theme=dark'])
    >>> token_option(["--Voila.token", "s3cret"])
    ('s3cret', [])
    >>> token_option(["--token"])
    (None, [])
    """
    token, rest, args = None, [], list(voila_args)
    while args:
        arg = args.pop(0)
        name, equals, value = arg.partition("=")
        if name in ("--token", "--Voila.token"):
            if equals:
                token = value
            elif name == "--Voila.token" or (args and not args[0].startswith("-")):
                token = args.pop(0) if args else None
            continue
        rest.append(arg)
    return (token or None), rest


def machine_addresses() -> list[str]:
    """This machine's IPv4 addresses other than loopback, as other machines may reach it: from
    ``ip -o -4 addr show up``, else from the kernel's table of local addresses
    (``/proc/net/fib_trie``; both Linux), else from what the host name resolves to and the
    address a datagram to a private network would leave from (no packet is sent)."""
    found: list[str] = []
    ip = shutil.which("ip")
    if ip:
        try:
            out = subprocess.run([ip, "-o", "-4", "addr", "show", "up"], capture_output=True,
                                 text=True, timeout=5).stdout
            found += re.findall(r"\binet (\d+\.\d+\.\d+\.\d+)/", out)
        except (OSError, subprocess.SubprocessError):
            pass
    if not found:
        try:
            trie = Path("/proc/net/fib_trie").read_text()
            found += re.findall(r"\|-- (\d+\.\d+\.\d+\.\d+)\n\s+/32 host LOCAL", trie)
        except OSError:
            pass
    if not [a for a in found if not a.startswith("127.")]:
        try:
            found += [info[4][0] for info in socket.getaddrinfo(socket.gethostname(), None,
                                                                socket.AF_INET)]
        except OSError:
            pass
        try:
            with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as probe:
                probe.connect(("10.255.255.255", 1))  # UDP: only picks the outgoing address
                found.append(probe.getsockname()[0])
        except OSError:
            pass
    return list(dict.fromkeys(a for a in found if not ipaddress.ip_address(a).is_loopback
                              and a != "0.0.0.0"))


def app_urls(ip: str, port: int, token: str | None) -> list[tuple[str, str]]:
    """The app's addresses, token included, with who can use each: for every interface, one per
    address of the machine, then the loopback one; else the one address it is bound to.

    >>> app_urls("127.0.0.1", 8866, None)
    [('http://127.0.0.1:8866/', 'this machine only')]
    >>> app_urls("::1", 9000, "abcd")
    [('http://[::1]:9000/?token=abcd', 'this machine only')]
    """
    query = f"?token={token}" if token else ""

    def url(host: str) -> str:
        host = f"[{host}]" if ":" in host else host
        return f"http://{host}:{port}/{query}"

    if ip in EVERY_INTERFACE:
        urls = [(url(address), "the room") for address in machine_addresses()]
        return urls + [(url("127.0.0.1"), "this machine")]
    return [(url(ip), "this machine only" if is_loopback(ip) else "the room")]


def local_url(ip: str, port: int) -> str:
    """Where this machine reaches the server: loopback when it listens on every interface.

    >>> local_url("0.0.0.0", 8866), local_url("::", 8866), local_url("10.0.0.2", 80)
    ('http://127.0.0.1:8866/', 'http://[::1]:8866/', 'http://10.0.0.2:80/')
    """
    host = {"": "127.0.0.1", "*": "127.0.0.1", "0.0.0.0": "127.0.0.1", "::": "::1"}.get(ip, ip)
    return f"http://[{host}]:{port}/" if ":" in host else f"http://{host}:{port}/"


def check_port_free(ip: str, port: int) -> None:
    """Fail, saying what to do, if something listens on ``port`` already (Voila would move to
    another port, and the printed address would be wrong)."""
    family = socket.AF_INET6 if ":" in ip else socket.AF_INET
    host = ip if ip not in ("", "*") else "0.0.0.0"
    with socket.socket(family, socket.SOCK_STREAM) as sock:
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)  # as Tornado binds
        try:
            sock.bind((host, port))
        except OSError as error:
            raise SystemExit(f"present: cannot listen on {ip or '*'}:{port} ({error.strerror}); "
                             f"choose another port, e.g. make present PORT={port + 1}") from None
