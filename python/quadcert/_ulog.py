"""PX4 ULog files from Python, read by quadcert's C++ reader (analysis/ulog.h), in the shape pyulog
users know: ``ULog.data_list`` of datasets with ``name``, ``multi_id`` and ``data`` (a dict of NumPy
arrays, one per flattened field, ``timestamp`` in µs as uint64), ``get_dataset(name, multi_id)``,
``msg_info_dict``, ``initial_parameters``, ``changed_parameters``, ``logged_messages``, ``dropouts``.

    log = quadcert.read_ulog("flight.ulg")
    att = log.get_dataset("vehicle_attitude")
    att.data["timestamp"], att.data["q[0]"]
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Dict, List, Tuple

import numpy as np

from . import _quadcert


@dataclass
class Dataset:
    """One subscription of the log: a topic and its instance."""
    name: str
    multi_id: int
    data: Dict[str, np.ndarray]
    field_names: List[str] = field(default_factory=list)
    field_types: List[str] = field(default_factory=list)
    message_size: int = 0
    timestamps_monotone: bool = True

    def __len__(self) -> int:
        return len(self.data["timestamp"])


@dataclass
class LoggedMessage:
    timestamp: int
    log_level: int
    log_level_str: str
    message: str
    tag: int = -1


class ULog:
    """A parsed ULog file (see the module docstring)."""

    def __init__(self, d: dict):
        self.version: int = d["version"]
        self.start_timestamp: int = d["start_timestamp"]
        self.last_timestamp: int = d["last_timestamp"]
        # as pyulog: a subscription without data is not a dataset (its names stay in empty_topics)
        datasets = [Dataset(**t) for t in d["topics"]]
        self.data_list: List[Dataset] = [ds for ds in datasets if len(ds) > 0]
        self.empty_topics: List[Tuple[str, int]] = [(ds.name, ds.multi_id) for ds in datasets if len(ds) == 0]
        self.msg_info_dict: Dict[str, str] = d["info"]
        self.msg_info_multiple_dict: Dict[str, list] = d["info_multiple"]
        self.initial_parameters: Dict[str, float] = d["parameters"]
        self.changed_parameters: List[Tuple[int, str, float]] = d["changed_parameters"]
        self.default_parameters: List[Tuple[str, int, float]] = d["default_parameters"]
        self.logged_messages: List[LoggedMessage] = [LoggedMessage(*m) for m in d["messages"] if m[4] < 0]
        self.logged_messages_tagged: Dict[int, List[LoggedMessage]] = {}
        for m in d["messages"]:
            if m[4] >= 0:
                self.logged_messages_tagged.setdefault(m[4], []).append(LoggedMessage(*m))
        self.events: List[LoggedMessage] = [LoggedMessage(*m) for m in d["events"]]
        self.dropouts: List[Tuple[int, int]] = d["dropouts"]
        self.warnings: List[Tuple[int, str]] = d["warnings"]
        self.file_corruption: bool = d["corrupt"]

    def get_dataset(self, name: str, multi_id: int = 0) -> Dataset:
        """The dataset of topic ``name``, instance ``multi_id`` (KeyError when absent, as pyulog's)."""
        for ds in self.data_list:
            if ds.name == name and ds.multi_id == multi_id:
                return ds
        raise KeyError(f"{name} (multi_id {multi_id}) is not in the log")


def read_ulog(path: str) -> ULog:
    """Reads a PX4 ULog file; raises quadcert.InputError when it cannot be read."""
    return ULog(_quadcert.read_ulog(str(path)))
