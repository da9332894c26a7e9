"""What the distributed tests' drivers share: run a worker script once serially (pvbatch) and once
under mpirun with --symmetric pvbatch ranks, each writing its results under its own prefix."""
import argparse
import os
import subprocess


def parse_arguments(out_subfolder=""):
    """The distributed tests' command line: the plugin, --worker PREFIX (one run's worker), the
    pvbatch and mpirun to use, the rank count and the folder results go to (the tests' temporary
    folder, or out_subfolder in it)."""
    parser = argparse.ArgumentParser()
    parser.add_argument("plugin")
    parser.add_argument("--worker")
    parser.add_argument("--pvbatch", default="pvbatch")
    parser.add_argument("--mpirun", default="mpirun")
    parser.add_argument("--np", type=int, default=2)
    out = os.environ.get("TEXKIT_TEST_TEMP_DIR", ".")
    parser.add_argument("--out", default=os.path.join(out, out_subfolder) if out_subfolder else out)
    return parser.parse_args()


def run_serial_and_parallel(args, script, serial, parallel, tail=4000):
    """Runs `script PLUGIN --worker PREFIX` serially (prefix `serial`) and on args.np ranks
    (prefix `parallel`). Returns both runs' output, or None (with a FAILED line) when one fails.

    pvpython initialises MPI as a singleton and leaves Open MPI's variables in its environment;
    an mpirun started with them fails at once (exit 1, no output), so the workers get none.
    An Xvfb started without -noreset (xvfb-run's default) resets when its last client
    disconnects; ParaView opens and closes a display while it starts, so its window may then meet
    a resetting server ("bad X server connection" and an abort, or a GLXBadContext X error; 3 of
    11 runs of a one-sphere pvbatch script here, none of 6 with -noreset). Such a run is repeated,
    up to four times; any other failure counts.
    """
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("OMPI_", "PMIX_", "OPAL_", "ORTE_", "HYDRA_", "PMI_"))}
    commands = [
        [args.pvbatch, script, args.plugin, "--worker", serial],
        [args.mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(args.np),
         args.pvbatch, "--symmetric", script, args.plugin, "--worker", parallel],
    ]
    outputs = []
    for command in commands:
        for attempt in range(4):
            print("running:", " ".join(command), flush=True)
            done = subprocess.run(command, env=env, timeout=600, stdout=subprocess.PIPE,
                                  stderr=subprocess.STDOUT, text=True)
            print(done.stdout[-tail:], flush=True)
            x_failure = ("bad X server connection" in done.stdout
                         or "X Error of failed request" in done.stdout)
            if done.returncode == 0 or not x_failure:
                break
            print("(X server refused the window; running again)", flush=True)
        if done.returncode != 0:
            print("FAILED: worker exited with", done.returncode)
            return None
        outputs.append(done.stdout)
    return outputs


def run_and_load(args, script, name, tail=4000):
    """run_serial_and_parallel with the prefixes args.out/NAME-serial and args.out/NAME-parallel
    (the folder made when missing), then both workers' .npz results. Returns (prefixes, outputs,
    results), each a (serial, parallel) pair, or None when a run failed."""
    import numpy as np
    os.makedirs(args.out, exist_ok=True)
    prefixes = tuple(os.path.join(args.out, name + suffix) for suffix in ("-serial", "-parallel"))
    outputs = run_serial_and_parallel(args, script, prefixes[0], prefixes[1], tail=tail)
    if outputs is None:
        return None
    return prefixes, outputs, tuple(np.load(prefix + ".npz") for prefix in prefixes)


def sphere_on_rank_zero(pv, **settings):
    """A ProgrammableSource with vtkSphereSource's sphere on rank 0 (or in a serial run) and
    nothing on the other ranks; `settings` name the sphere's setters without 'Set', e.g.
    Center=(1.0, 2.0, 3.0), Radius=10.0."""
    def arguments(value):
        return ", ".join(repr(v) for v in (value if isinstance(value, tuple) else (value,)))
    source = pv.ProgrammableSource()
    source.OutputDataSetType = "vtkPolyData"
    source.Script = (
        "from vtkmodules.vtkFiltersSources import vtkSphereSource\n"
        "from vtkmodules.vtkParallelCore import vtkMultiProcessController\n"
        "controller = vtkMultiProcessController.GetGlobalController()\n"
        "if controller is None or controller.GetLocalProcessId() == 0:\n"
        "    sphere = vtkSphereSource()\n"
        + "".join("    sphere.Set%s(%s)\n" % (name, arguments(value)) for name, value in settings.items())
        + "    sphere.Update()\n"
        "    self.GetOutput().ShallowCopy(sphere.GetOutput())\n")
    return source
