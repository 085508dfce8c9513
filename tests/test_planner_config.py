"""The planner's settings: nested by concern, ranges checked when made, read from YAML files and
`--planner` overrides, each bad value one error naming the field (and the file)."""

import pytest

from regrasp_tamp.planner import PlannerConfig


def test_overrides_and_files_set_fields_by_section(tmp_path):
    path = tmp_path / "planner.yaml"
    path.write_text("search: {max_depth: 2}\nplacements:\n  table_spots_xy: [[0.4, 0.1]]\n  threshold: 1\n")
    config = PlannerConfig.from_yaml(path)
    assert config.search.max_depth == 2 and config.placements.table_spots_xy == ((0.4, 0.1),)
    assert config.placements.threshold == 1.0 and isinstance(config.placements.threshold, float)
    assert config.turnover == PlannerConfig().turnover  # the rest keeps the defaults
    tuned = config.with_overrides(["grasps.fallback_com_offset_m=null", "certification.enabled=false"])
    assert tuned.grasps.fallback_com_offset_m is None and not tuned.certification.enabled
    assert tuned.search.max_depth == 2


@pytest.mark.parametrize("item, field", [
    ("placements.threshold=1.5", "placements.threshold"),
    ("placements.num_samples=2.5", "placements.num_samples"),
    ("placements.num_samples=true", "placements.num_samples"),
    ("placements.num_samples=0", "placements.num_samples"),
    ("search.max_depth=-1", "search.max_depth"),
    ("search.algorithm=bfs", "search.algorithm"),
    ("motion.time_limit_s=.nan", "motion.time_limit_s"),
    ("grasps.source=mesh", "grasps.source"),
    ("placements.table_spots_xy=[]", "placements.table_spots_xy"),
    ("turnover.no_such_field=1", "turnover.no_such_field"),
    ("no_section=1", "no_section"),
])
def test_a_bad_value_is_one_error_naming_the_field(item, field):
    with pytest.raises(ValueError, match=field.replace(".", r"\.")):
        PlannerConfig().with_overrides([item])


def test_a_bad_config_file_names_the_file_and_the_field(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("turnover: {yaws: 0}\n")
    with pytest.raises(ValueError, match=r"bad\.yaml: .*turnover\.yaws must be an integer >= 1"):
        PlannerConfig.from_yaml(path)
    path.write_text("- just a list\n")
    with pytest.raises(ValueError, match=r"bad\.yaml: expected a mapping"):
        PlannerConfig.from_yaml(path)
    with pytest.raises(ValueError, match=r"missing\.yaml: cannot read"):
        PlannerConfig.from_yaml(tmp_path / "missing.yaml")
