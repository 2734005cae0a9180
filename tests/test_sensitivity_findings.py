"""sensitivity.findings: the sweep's summary rows read out per gait, as printed statements."""

from quadlib.course.experiments.sensitivity import findings


def row(p10, p90, median, same=1.0):
    return {"gait": "trot", "reference_distance": 9.0, "reference_fitness": 8.0, "p10": p10, "p90": p90,
            "fitness_median": median, "same_name": same}


def test_findings_give_the_widest_stray_of_the_distance_percentiles():
    assert "within 0.90 m of the unperturbed 9.00 m (10%)" in findings([row(8.8, 9.1, 3.0), row(8.1, 9.0, 9.0)])[0]


def test_findings_count_the_rows_whose_median_fitness_is_below_the_unperturbed():
    assert findings([row(9, 9, 3.0), row(9, 9, 9.0)])[0].endswith("3.00 to 9.00 m against the unperturbed 8.00 m, "
                                                                  "below it in 1 of 2 rows")


def test_findings_give_the_range_of_how_often_the_name_held():
    assert "same name in 50% to 100% of runs" in findings([row(9, 9, 3.0, 0.5), row(9, 9, 3.0)])[0]
