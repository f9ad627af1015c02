"""Ship a trained model into the zoo (``planing_env/agents/zoo/<name>/``), where ``zoo:<name>`` finds it.

    python -m tools.zoo RUN_DIR NAME [--dataset] [--command "planing-env distil ..."]

Copies the run's final model (``<algo>.zip``), its ``VecNormalize`` statistics and its training record,
renamed to ``<name>.zip``, ``<name>_vecnormalize.pkl`` and ``<name>_train_info.json``; the record gains the
command that made the run and the date it was shipped. ``--dataset`` also ships a distillation run's labels
(``dataset.npz``), which ``planing-env distil --dataset zoo:<name>`` starts from. A developer's tool: it
works on a checkout, not on an installed package.
"""

from __future__ import annotations

import argparse
import datetime
import json
import shutil
from pathlib import Path

ZOO = Path(__file__).resolve().parents[1] / "planing_env" / "agents" / "zoo"


def ship(run_dir: str | Path, name: str, *, dataset: bool = False, command: str | None = None,
         zoo: Path = ZOO) -> Path:
    """Copy a finished run into ``zoo/<name>/`` and return the model's new path."""
    run = Path(run_dir)
    record_path = run / "train_info.json"
    if not record_path.is_file():
        raise ValueError(f"{run} is not a finished run (no train_info.json)")
    record = json.loads(record_path.read_text())
    model = run / f"{record['algo']}.zip"
    stats = run / f"{record['algo']}_vecnormalize.pkl"
    for path in (model, stats):
        if not path.is_file():
            raise ValueError(f"{path} is missing")
    shield = None
    if record.get("shield"):  # a model that runs behind a nose-dive shield ships with it
        from planing_env.agents.shield import shield_path

        shield = shield_path(model)
        if not shield.is_file():
            raise ValueError(f"{shield} is missing (the run's record names a shield)")
    out = zoo / name
    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    shutil.copyfile(model, out / f"{name}.zip")
    shutil.copyfile(stats, out / f"{name}_vecnormalize.pkl")
    if shield is not None:
        shutil.copyfile(shield, out / f"{name}_shield.npz")
    record["shipped"] = {"name": name, "date": datetime.date.today().isoformat(), "command": command}
    (out / f"{name}_train_info.json").write_text(json.dumps(record, indent=2) + "\n")
    if dataset:
        source = run / "dataset.npz"
        if not source.is_file():
            raise ValueError(f"{source} is missing (only a distillation run has labels)")
        shutil.copyfile(source, out / "dataset.npz")
    return out / f"{name}.zip"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m tools.zoo", description=__doc__.split("\n\n")[0])
    p.add_argument("run_dir")
    p.add_argument("name")
    p.add_argument("--dataset", action="store_true", help="ship the run's dataset.npz too")
    p.add_argument("--command", default=None, help="the command that made the run (recorded)")
    args = p.parse_args(argv)
    print(ship(args.run_dir, args.name, dataset=args.dataset, command=args.command))
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
