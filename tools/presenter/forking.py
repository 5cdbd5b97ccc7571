"""The room's kernels forked from its zygote (:mod:`presenter.zygote`), on Jupyter's side: a
provisioner and the kernel manager that uses it, by Jupyter Client's public API (a
provisioner's ``launch_kernel`` and its ``process``, ``pid`` and ``pgid``; a kernel manager's
``start_kernel``, ``kernel_id`` and ``provisioner``, set before the start as a restart keeps
it)."""

from __future__ import annotations

import os
import uuid
from pathlib import Path
from typing import Any

from jupyter_client.provisioning import LocalProvisioner
from jupyter_server.services.kernels.kernelmanager import ServerKernelManager

from .zygote import Zygote, forkable


class ZygoteProvisioner(LocalProvisioner):
    """Jupyter's local provisioner, the kernel forked by the :class:`Zygote` when it can be
    (:func:`forkable`); otherwise, or if the zygote fails, started by ``Popen`` as before."""

    async def launch_kernel(self, cmd: list[str], **kwargs: Any):
        if not forkable(cmd):
            return await super().launch_kernel(cmd, **kwargs)
        env = dict(kwargs.get("env") or os.environ)
        cwd = str(kwargs.get("cwd") or Path.cwd())
        try:
            kernel = await Zygote.instance().fork(cmd, env, cwd)
        except (OSError, RuntimeError, ValueError) as error:
            self.log.warning("present: a kernel started anew, not forked (%r)", error)
            return await super().launch_kernel(cmd, **kwargs)
        self.process = kernel  # type: ignore[assignment]  # Popen's interface
        self.pid = self.pgid = kernel.pid  # the kernel leads its own process group
        self.cwd = cwd
        return self.connection_info


class ForkingKernelManager(ServerKernelManager):
    """Jupyter Server's kernel manager for one kernel, provisioned by a
    :class:`ZygoteProvisioner`."""

    async def start_kernel(self, *args: Any, **kw: Any):
        if self.provisioner is None:  # (a restart keeps it)
            self.kernel_id = self.kernel_id or kw.get("kernel_id") or str(uuid.uuid4())
            self.provisioner = ZygoteProvisioner(kernel_id=self.kernel_id,
                                                 kernel_spec=self.kernel_spec, parent=self)
        return await super().start_kernel(*args, **kw)
