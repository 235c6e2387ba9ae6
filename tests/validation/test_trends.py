"""The note's three trends, counted on the computed tables and -- the same way -- on the note's own
Tables 5-11, so that the computed counts can be read against what the printed tables show."""

import numpy as np

from calmberth.validation import _pairs_not_rising, _size_pairs, all_cases, published_trends


def test_pairs_not_rising_counts_ties_as_holding_and_leaves_out_missing_cells():
    t = np.array([[0.5, 0.5, 0.3, 0.4],
                  [0.5, np.nan, 0.2, 0.1]])
    # along the periods: row 0 holds 0.5->0.5 and 0.5->0.3, fails 0.3->0.4; row 1 holds 0.2->0.1,
    # its two pairs with the missing cell are not counted
    assert _pairs_not_rising(t, 1) == [3, 4]
    # along the angles: 0.5->0.5 holds, 0.3->0.2 holds, 0.4->0.1 holds; the missing cell's pair not counted
    assert _pairs_not_rising(t, 0) == [3, 3]


def test_size_pairs_cap_at_the_smaller_ships_limit_so_the_cap_does_not_decide():
    small = np.full((2, 2), 0.3)               # capped at its limit of 0.3 m
    large_low = np.full((2, 2), 0.29)          # a larger ship that allows less: the trend fails
    large_capped = np.array([[0.5, 0.4], [0.35, 0.3]])  # above 0.3 m everywhere: the trend holds
    assert _size_pairs({"x": [(1000.0, 0.3, small), (3000.0, 0.5, large_low)]}) == {"x": [0, 1]}
    # order of the list does not matter: sizes are sorted
    assert _size_pairs({"x": [(3000.0, 0.5, large_capped), (1000.0, 0.3, small)]}) == {"x": [1, 1]}
    # a missing cell is left out of its table's mean, not counted as zero
    with_gap = np.array([[0.5, np.nan], [0.5, 0.5]])
    assert _size_pairs({"x": [(1000.0, 0.5, np.full((2, 2), 0.45)), (3000.0, 0.5, with_gap)]}) == {"x": [1, 1]}


def test_tn779_tables_5_11_trends_in_the_published_tables():
    """Tables 5-11 (errata corrected): every neighbouring pair of the 40 cases is counted, the two
    cells the note did not compute (tanker, '----') leave their pairs out, and the printed tables
    show the trends in most pairs but not all (which is why the computed counts are shown beside
    them)."""
    r = published_trends(all_cases())
    tr = r["trends"]
    # 40 tables of 4 angles x 6 periods: 40 x 4 x 5 = 800 period pairs, 40 x 3 x 6 = 720 angle
    # pairs, less those that touch a missing cell; 33 pairs of consecutive sizes over the 7 types
    assert 790 <= tr["falls_with_period"][1] < 800
    assert 710 <= tr["falls_towards_60deg"][1] < 720
    assert tr["rises_with_size"][1] == 33
    assert sum(v[1] for v in r["size_trend_by_type"].values()) == 33
    for name, (holds, pairs) in tr.items():
        assert 0.85 * pairs <= holds <= pairs, name
    # the printed tables do not rise with size everywhere: at least one pair falls
    assert tr["rises_with_size"][0] < 33
    # the errata change the counts (they are the corrected cells): the printed tables differ
    printed = published_trends(all_cases(), errata="printed")["trends"]
    assert printed != tr
