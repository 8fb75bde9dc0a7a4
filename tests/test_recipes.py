"""Training recipes (training/recipes/): every shipped policy's recipe parses and
holds only known fields, the manifest names them, `--set` overrides apply and are
type-checked, bad keys fail before any training, and a run stores its resolved
recipe in its checkpoint and run dir."""
import json
import re
import tomllib
from pathlib import Path

import pytest

torch = pytest.importorskip("torch")

from training.recipes import RECIPES_DIR, RecipeError, dump_recipe, read_recipe  # noqa: E402
from training.train import load_recipe, run_config  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
SHIPPED = ("follow", "sit", "getup")
# A run of a few seconds (as tests/test_training.py's smoke runs).
SMALL_PPO = {"num_envs": 12, "horizon": 4, "minibatches": 2, "epochs": 1, "actor_hidden": [64, 32],
             "critic_hidden": [64, 32], "disc_hidden": [64, 32], "disc_replay_size": 1000}


@pytest.fixture(autouse=True)
def _at_the_repo_root(monkeypatch):
    monkeypatch.chdir(REPO)  # recipes name their files relative to it, as the docs run them


def test_there_is_a_recipe_per_shipped_policy_and_each_parses_into_known_fields():
    assert sorted(p.stem for p in RECIPES_DIR.glob("*.toml")) == sorted(SHIPPED)
    for task in SHIPPED:
        recipe = load_recipe(task, RECIPES_DIR / f"{task}.toml")  # raises on any unknown or mistyped key
        assert recipe.data["policy"] == task
        assert recipe.data["source"] == f"training/recipes/{task}.toml"
        assert recipe.values["task"] and recipe.values["ppo"]


def test_each_manifest_entry_names_an_existing_recipe_of_its_task():
    manifest = json.loads((REPO / "models" / "manifest.json").read_text())
    assert sorted(manifest["policies"]) == sorted(SHIPPED)
    for task, entry in manifest["policies"].items():
        path = REPO / entry["recipe"]
        assert path.is_file(), f"{task}: {entry['recipe']} is missing"
        assert read_recipe(path)["policy"] == task


def test_each_recipe_reproduces_the_config_of_the_checkpoint_it_continues_and_names_existing_data():
    for task in SHIPPED:
        recipe = load_recipe(task, RECIPES_DIR / f"{task}.toml")
        start, ppo = recipe.values["start"], recipe.values["ppo"]
        assert run_config(start["resume_from"], ppo) == run_config(None, ppo), task
        for key, value in recipe.values["task"].items():
            if key.endswith("_db"):
                assert (REPO / value).is_file(), f"{task}: task.{key} = {value}"


def test_set_overrides_apply_and_are_typed():
    recipe = load_recipe("sit", RECIPES_DIR / "sit.toml", [
        "task.precision_reward=0.5", "ppo.lr=1e-4", "ppo.std_bounds=[0.005, 0.03]",
        "task.iet_steps=none", "task.start_distance=[1, 3]", "ppo.actor_hidden=[64, 32]",
        "start.resume_from=training/runs/sit/checkpoint.pt"])
    task, ppo = recipe.values["task"], recipe.values["ppo"]
    assert task["precision_reward"] == 0.5 and task["iet_steps"] is None
    assert task["start_distance"] == (1.0, 3.0) and all(isinstance(v, float) for v in task["start_distance"])
    assert task["route_reward"] is True  # the file's values stay
    assert ppo["lr"] == 1e-4 and ppo["std_bounds"] == (0.005, 0.03) and ppo["actor_hidden"] == (64, 32)
    assert recipe.values["start"]["resume_from"] == "training/runs/sit/checkpoint.pt"  # a bare word is a string
    assert recipe.data["task"]["precision_reward"] == 0.5 and recipe.data["overrides"][0] == "task.precision_reward=0.5"
    for item, message in [("task.precision_reward=high", 'task.precision_reward = "high": expected a number'),
                          ("task.route_reward=1", "task.route_reward = 1: expected true/false"),
                          ("ppo.num_envs=1.5", "ppo.num_envs = 1.5: expected an integer"),
                          ("ppo.std_bounds=[0.1]", "ppo.std_bounds = [0.1]: expected an array of 2 numbers"),
                          ("task.seated_db=x.npz", "unknown key task.seated_db: SitTask")]:  # getup's, not sit's
        with pytest.raises(RecipeError, match=re.escape(message)):
            load_recipe("sit", RECIPES_DIR / "sit.toml", [item])


def test_an_unknown_key_is_a_clear_error_before_any_training(tmp_path):
    with pytest.raises(RecipeError, match=r"unknown key task\.nope: SitTask has no such field "
                                          r"\(known task keys: episode_s, .*precision_reward"):
        load_recipe("sit", None, ["task.nope=1"])
    with pytest.raises(RecipeError, match=r"unknown key ppo\.learning_rate: AmpPpoConfig .* lr, "):
        load_recipe("sit", None, ["ppo.learning_rate=1e-4"])
    with pytest.raises(RecipeError, match="unknown key 'optim'.*sections start, task, ppo"):
        load_recipe("follow", None, ["optim.lr=1"])
    with pytest.raises(RecipeError, match="expected SECTION.KEY=VALUE"):
        load_recipe("follow", None, ["lr=1"])
    with pytest.raises(RecipeError, match='trains "getup", not "sit"'):
        load_recipe("sit", RECIPES_DIR / "getup.toml")

    from interscene.cli import main

    run = tmp_path / "run"
    with pytest.raises(SystemExit, match=r"train sit: unknown key task\.nope"):
        main(["train", "sit", "--run-dir", str(run), "--set", "task.nope=1"])
    assert not run.exists()  # nothing was built


def test_a_run_refuses_a_checkpoint_it_would_overwrite_without_continuing_it(tmp_path):
    from interscene.cli import main

    (tmp_path / "checkpoint.pt").write_bytes(b"")
    with pytest.raises(SystemExit, match="holds a checkpoint this run would overwrite"):
        main(["train", "follow", "--run-dir", str(tmp_path)])
    with pytest.raises(SystemExit, match="would overwrite"):  # another checkpoint's continuation
        main(["train", "sit", "--recipe", str(RECIPES_DIR / "sit.toml"), "--run-dir", str(tmp_path)])


def test_dump_recipe_round_trips_through_tomllib():
    data = {"policy": "sit", "source": 'C:\\odd "dir"/x.toml', "overrides": ["task.x=1"],
            "start": {}, "task": {"a": 1e-6, "b": 80000000.0, "c": [1.0, 5.0], "d": True, "e": "none"},
            "ppo": {"f": [64, 32], "g": -3, "h": float("inf")}}
    assert tomllib.loads(dump_recipe(data)) == data


def test_a_run_stores_its_resolved_recipe_in_the_checkpoint_and_run_dir(tmp_path):
    from training.export import ship_checkpoint
    from training.train import train_cli

    recipe_path = tmp_path / "tiny.toml"
    recipe_path.write_text(dump_recipe({"policy": "follow", "start": {"bc_steps": 5},
                                        "task": {"slip_penalty": 0.25}, "ppo": SMALL_PPO}))
    run = tmp_path / "run"
    train_cli("follow", recipe=recipe_path, overrides=["task.episode_s=2.0"], iterations=1, run_dir=run,
              export=False)
    expected = {"policy": "follow", "source": str(recipe_path.resolve()), "overrides": ["task.episode_s=2.0"],
                "start": {"bc_steps": 5}, "task": {"slip_penalty": 0.25, "episode_s": 2.0}, "ppo": SMALL_PPO}
    ckpt = torch.load(run / "checkpoint.pt", weights_only=False)
    assert ckpt["recipe"] == expected and ckpt["iteration"] == 1
    assert ckpt["config"]["num_envs"] == 12 and ckpt["config"]["actor_hidden"] == (64, 32)
    assert tomllib.loads((run / "recipe.toml").read_text()) == expected
    assert load_recipe("follow", run / "recipe.toml").values == load_recipe(
        "follow", recipe_path, ["task.episode_s=2.0"]).values  # the stored recipe is a recipe itself

    entry = ship_checkpoint("follow", run / "checkpoint.pt", tmp_path / "models")
    assert entry["recipe"] == str(recipe_path.resolve())
    manifest = json.loads((tmp_path / "models" / "manifest.json").read_text())
    assert manifest["policies"]["follow"]["recipe"] == entry["recipe"]

    # --resume continues the run dir's checkpoint as it stands, in place of the recipe's [start]
    train_cli("follow", recipe=recipe_path, resume=True, iterations=1, run_dir=run, export=False)
    ckpt = torch.load(run / "checkpoint.pt", weights_only=False)
    assert ckpt["iteration"] == 2 and ckpt["recipe"]["start"] == {"resume_from": str(run / "checkpoint.pt")}
    assert ckpt["recipe"]["task"] == {"slip_penalty": 0.25}
