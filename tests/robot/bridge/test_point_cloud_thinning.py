"""Point clouds cut to a bounded size in their encoded bytes, as the generated decoder reads them."""

from __future__ import annotations

import pytest

from lcmtypes import point_cloud_t
from robot.bridge.point_cloud_thinning import thin_point_cloud


def cloud(count: int, colored: bool = True) -> point_cloud_t:
    message = point_cloud_t()
    message.utime, message.frame_name, message.num_points = 42, "world", count
    message.x = [0.01 * index for index in range(count)]
    message.y = [-0.5 * index for index in range(count)]
    message.z = [1.0 + index for index in range(count)]
    message.colors_size = 3 * count if colored else 0
    message.colors_rgb = bytes(index % 251 for index in range(message.colors_size))
    return message


@pytest.mark.parametrize("colored", [True, False])
def test_a_large_cloud_keeps_every_kth_point_with_its_colour(colored: bool) -> None:
    original = cloud(1001, colored)
    thinned = point_cloud_t.decode(thin_point_cloud(original.encode(), max_points=100))
    assert thinned.num_points == 91  # stride 11: points 0, 11, ..., 990
    assert (thinned.utime, thinned.frame_name) == (42, "world")
    assert thinned.x == pytest.approx(original.x[::11])
    assert thinned.y == pytest.approx(original.y[::11])
    assert thinned.z == pytest.approx(original.z[::11])
    expected = b"".join(original.colors_rgb[3 * i : 3 * i + 3] for i in range(0, 1001, 11))
    assert bytes(thinned.colors_rgb) == expected
    assert thinned.colors_size == len(expected)


def test_a_cloud_within_the_bound_is_forwarded_as_it_came() -> None:
    data = cloud(50).encode()
    assert thin_point_cloud(data, max_points=50) == data


def test_bytes_that_are_not_a_whole_cloud_are_refused() -> None:
    data = cloud(200).encode()
    with pytest.raises(ValueError, match="expected"):
        thin_point_cloud(data[:-5], max_points=10)
    with pytest.raises(ValueError, match="not a point_cloud_t"):
        thin_point_cloud(b"x" * 64, max_points=10)
    with pytest.raises(ValueError, match="truncated"):
        thin_point_cloud(data[:30], max_points=10)
