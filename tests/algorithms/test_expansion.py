"""FOON-EXP: units derived by substituting a similar object label, as the reference expands a network."""

from __future__ import annotations

from foonql.algorithms import expand_units
from foonql.formats import parse_foon
from foonql.model import ObjectNode, State, relabel_node, relabel_unit, unit_labels

STIR = ("O1\tspoon\t1\nS1\tclean\nO2\tpot\t0\nS2\tcontains\t{water,salt}\nM1\tstir\n"
        "O1\tspoon\t1\nS3\tdirty\nS4\tin\t[pot]\nO2\tpot\t0\nS5\tstirred\n//\n"
        "O3\tladle\t1\nS1\tclean\nM2\tpick-and-place\nO3\tladle\t1\nS4\tin\t[pot]\n//\n"
        "O4\tsalt\t1\nS6\tgranulated\nO5\tpepper\t1\nS6\tgranulated\nO2\tpot\t0\nS7\tempty\nM3\tpour\n"
        "O2\tpot\t0\nS2\tcontains\t{salt,pepper}\n//\n")


def _units():
    return list(parse_foon(STIR, "stir.txt").units)


def _similar(pairs):
    def similar(label):
        return [(other, score) for (one, other), score in pairs.items() if one == label]
    return similar


def test_relabelling_reaches_labels_ingredients_and_related_objects():
    node = ObjectNode("spoon", (State("in", related="pot"), State("contains", {"salt", "water"})))
    assert str(relabel_node(node, "salt", "sugar")) == "spoon (in [pot], contains {sugar,water})"
    assert str(relabel_node(node, "pot", "bowl")) == "spoon (in [bowl], contains {salt,water})"
    assert relabel_node(node, "knife", "fork") is node
    stir = _units()[0]
    assert str(relabel_unit(stir, "spoon", "ladle")) == (
        "ladle (clean), pot (contains {salt,water}) -[stir]-> ladle (dirty, in [pot]), pot (stirred)")
    assert relabel_unit(stir, "spoon", "ladle").sources == frozenset()
    assert unit_labels(stir) == {"spoon", "pot", "water", "salt"}


def test_each_label_of_an_object_node_is_substituted_by_each_similar_label():
    units = _units()
    derived = expand_units(units, _similar({("spoon", "ladle"): 0.82, ("ladle", "spoon"): 0.82,
                                            ("salt", "sugar"): 0.9}))
    made = {str(item.unit): (str(item.original), str(item.substitution)) for item in derived}
    assert made == {
        "ladle (clean), pot (contains {salt,water}) -[stir]-> ladle (dirty, in [pot]), pot (stirred)":
            (str(units[0]), "spoon -> ladle (wup 0.82)"),
        "spoon (clean) -[pick-and-place]-> spoon (in [pot])": (str(units[1]), "ladle -> spoon (wup 0.82)"),
        "sugar (granulated), pepper (granulated), pot (empty) -[pour]-> pot (contains {pepper,sugar})":
            (str(units[2]), "salt -> sugar (wup 0.90)"),
    }
    # salt is only an ingredient in the stir unit, not an object node of it: not substituted there
    assert not any("water,sugar" in key or "sugar,water" in key for key in made)


def test_a_substitute_already_in_the_unit_and_a_unit_already_there_are_left_out():
    units = _units()
    # pepper is in the pour unit already: salt -> pepper would make one object of two
    assert expand_units(units, _similar({("salt", "pepper"): 0.95})) == []
    # the derived unit equals an annotated unit: nothing derived
    same = units[1]
    twin = relabel_unit(same, "ladle", "spoon")
    assert expand_units([same, twin], _similar({("ladle", "spoon"): 0.9, ("spoon", "ladle"): 0.9})) == []
    # two originals making the same unit: it is derived once, from the first
    derived = expand_units(units + units, _similar({("spoon", "ladle"): 0.82}))
    assert len(derived) == 1
