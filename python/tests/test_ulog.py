"""quadcert.read_ulog against what pyulog's ulog_info prints for PX4's sample logs
(tests/data/ulog/*_info.txt) and against the C++ command's log.json."""
import json
import os
import pathlib
import re
import subprocess

import numpy as np
import pytest

import quadcert

DATA = pathlib.Path(os.environ.get("QUADCERT_SOURCE_DIR", ".")) / "tests" / "data" / "ulog"


def info_table(path):
    """(name, multi_id) -> (message size, count) from pyulog's ulog_info text."""
    rows = {}
    for line in path.read_text().splitlines():
        m = re.match(r"^ (\S+) \((\d+), (\d+)\)\s+(\d+)\s+(\d+)$", line)
        if m:
            rows[(m.group(1), int(m.group(2)))] = (int(m.group(3)), int(m.group(4)))
    return rows


def test_counts_and_sizes_match_pyulog():
    log = quadcert.read_ulog(DATA / "sample_appended_multiple.ulg")
    expected = info_table(DATA / "sample_appended_multiple_info.txt")
    assert expected, "the expected table was not found"
    got = {(d.name, d.multi_id): (d.message_size, len(d)) for d in log.data_list}
    assert got == expected
    assert log.empty_topics, "the sample subscribes to topics it never logs"
    assert not set(log.empty_topics) & set(expected)


def test_datasets_are_numpy_arrays_in_the_fields_type():
    log = quadcert.read_ulog(DATA / "sample_log_small.ulg")
    att = log.get_dataset("vehicle_attitude")
    assert att.data["timestamp"].dtype == np.uint64
    assert att.data["q[0]"].dtype == np.float32
    assert np.all(np.diff(att.data["timestamp"].astype(np.int64)) > 0)
    q = np.stack([att.data[f"q[{i}]"] for i in range(4)])
    assert np.allclose(np.linalg.norm(q, axis=0), 1.0, atol=1e-5)  # unit quaternions
    assert log.get_dataset("actuator_outputs", 1).multi_id == 1
    with pytest.raises(KeyError):
        log.get_dataset("no_such_topic")
    assert log.msg_info_dict["sys_name"] == "PX4"
    assert [m.message for m in log.logged_messages][:1] == ["[commander] Takeoff detected"]
    assert isinstance(log.initial_parameters["SYS_AUTOSTART"], int)


def test_agrees_with_the_command(tmp_path):
    exe = os.environ.get("QUADCERT_EXE")
    if not exe:
        pytest.skip("QUADCERT_EXE not set")
    f = DATA / "sample_px4_events.ulg"
    subprocess.run([exe, "log", str(f), "--out", str(tmp_path / "out")], check=True, capture_output=True)
    j = json.loads((tmp_path / "out" / "log.json").read_text())
    log = quadcert.read_ulog(f)
    for d in log.data_list:
        key = d.name if d.multi_id == 0 else f"{d.name}/{d.multi_id}"
        assert j["topics"][key]["count"] == len(d)
    for name, multi_id in log.empty_topics:
        assert j["topics"][name if multi_id == 0 else f"{name}/{multi_id}"]["count"] == 0
    assert len(j["file"]["events"]) == len(log.events)


def test_bad_file_raises_input_error(tmp_path):
    p = tmp_path / "bad.ulg"
    p.write_bytes(b"ULog\x01\x12\x35\x01")  # a header cut short
    with pytest.raises(quadcert.InputError):
        quadcert.read_ulog(p)
    with pytest.raises(quadcert.InputError):
        quadcert.read_ulog(tmp_path / "missing.ulg")
