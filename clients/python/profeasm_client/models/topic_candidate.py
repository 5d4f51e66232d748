from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="TopicCandidate")



@_attrs_define
class TopicCandidate:
    """ A `sensor_msgs/msg/Imu` topic of a ROS 2 bag.

        Attributes:
            index (int): Its place in the order the bag first mentions its topics, which `topic` takes.
            topic (str): Its name, which `topic` also takes.
            messages (int): How many messages it holds.
            duration_s (float): From its first message to its last, by their log times.
            message_encoding (str): How its messages are serialised; only `cdr` is read.
     """

    index: int
    topic: str
    messages: int
    duration_s: float
    message_encoding: str





    def to_dict(self) -> dict[str, Any]:
        index = self.index

        topic = self.topic

        messages = self.messages

        duration_s = self.duration_s

        message_encoding = self.message_encoding


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "index": index,
            "topic": topic,
            "messages": messages,
            "duration_s": duration_s,
            "message_encoding": message_encoding,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        index = d.pop("index")

        topic = d.pop("topic")

        messages = d.pop("messages")

        duration_s = d.pop("duration_s")

        message_encoding = d.pop("message_encoding")

        topic_candidate = cls(
            index=index,
            topic=topic,
            messages=messages,
            duration_s=duration_s,
            message_encoding=message_encoding,
        )

        return topic_candidate

