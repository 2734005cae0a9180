"""The printed findings of notebook 07: statements computed from saved results, never typed."""

from quadlib.course.experiments.beyond.fidelity import DEFAULT
from quadlib.course.experiments.beyond.findings import (coevolve_findings, compare_findings, fidelity_findings,
                                                        robust_findings)


def run(label, seed, fitness, **extra):
    return {"label": label, "seed": seed, "fitness": fitness, "best_fitness": max(fitness), **extra}


def compare_result():
    return {"runs": [run("ga", 1, [1.0, 3.0]), run("ga", 2, [2.0, 2.5]),
                     run("random", 1, [1.0, 2.0]), run("random", 2, [2.0, 4.0])]}


def test_compare_findings_count_the_seeds_each_method_beat_random_on():
    assert "ga beat random on 1 of 2 seeds" in compare_findings(compare_result(), trot_fitness=8.0)


def test_compare_findings_give_the_best_run_as_a_share_of_the_trot():
    assert compare_findings(compare_result(), trot_fitness=8.0)[-1] == "best of all runs: 4.00 m = 50% of the Trot's 8.00 m"


def body(prox, hips):
    return {"prox_length": prox, "dist_length": 0.02, "hip_mode": hips}


def coevolve_result():
    best = [{"seed": s, "body": body(p, h), "fitness": f, "on_paper_body": {"fitness": 0.5}}
            for s, p, h, f in ((1, 0.07, "paper", 5.0), (2, 0.09, "conventional", 3.0))]
    return {"runs": [run("body+gait", 1, [5.0], worlds_built=40, evaluations=50, elapsed_s=10.0),
                     run("body+gait", 2, [3.0], worlds_built=45, evaluations=50, elapsed_s=12.0),
                     run("gait only", 1, [4.0], elapsed_s=9.0), run("gait only", 2, [3.5], elapsed_s=8.0)],
            "best_bodies": best}


def test_coevolve_findings_count_the_seeds_body_genes_won():
    assert coevolve_findings(coevolve_result())[1].endswith("body+gait beat gait only on 1 of 2 seeds")


def test_coevolve_findings_give_the_range_of_the_winners_thighs_and_their_hips():
    line = coevolve_findings(coevolve_result())[2]
    assert "prox_length 0.070 to 0.090 m" in line and "1 conventional, 1 paper" in line


def held(mean, std, positions):
    return {"nominal_fitness": 3.0, "final_positions": positions,
            "fitness_summary": {"mean": mean, "std": std, "min": 0.0, "max": 4.0},
            "distance_summary": {"mean": 3.0, "std": 0.5}}


def test_robust_findings_measure_how_far_off_the_x_axis_a_gait_ends():
    result = {"held_out": {"trot": held(2.0, 1.0, [[-1.0, 1.0], [-1.0, -1.0], [2.0, 0.0]])}, "runs": {}}
    assert robust_findings(result)[0].endswith("median 45 deg off the x axis")


def test_robust_findings_compare_the_spread_of_the_two_winners():
    result = {"held_out": {"nominal GA": held(1.0, 2.0, [[1.0, 0.0]]), "robust GA": held(2.0, 0.5, [[1.0, 0.0]])},
              "runs": {}}
    assert "spread is 0.25 times the nominal winner's" in robust_findings(result)[-1]


def fidelity_result():
    def row(label, cpu, fitness):
        return {"setting": {"label": label}, "cpu_s_per_eval": cpu, "fitness": fitness}
    return {"labels": ["random 0", "trot"],
            "rows": [row(DEFAULT.label, 0.4, [1.0, 9.0]), row("cheap", 0.1, [None, 2.0])]}


def agreement_rows():
    return [{"label": DEFAULT.label, "spearman": 1.0, "spearman_walkers": 1.0, "walkers": 2, "speedup_cpu": 1.0},
            {"label": "cheap", "spearman": 0.3, "spearman_walkers": None, "walkers": 2, "speedup_cpu": 4.0}]


def test_fidelity_findings_name_the_fastest_setting_other_than_the_default():
    assert "fastest: cheap, 4.0 times faster (CPU), Spearman 0.30" in fidelity_findings(
        fidelity_result(), agreement_rows(), gaits=("trot",))


def test_fidelity_findings_give_a_gait_under_every_setting():
    lines = fidelity_findings(fidelity_result(), agreement_rows(), gaits=("trot",))
    assert lines[-1] == f"trot: {DEFAULT.label} 9.00, cheap 2.00"
