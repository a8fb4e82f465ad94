"""The WordNet corpus cache, memoised lookups, Wu-Palmer similarity, and duplicates with WordNet."""

from __future__ import annotations

import gzip
import itertools
import re
from pathlib import Path

import pytest

from foonql.formats import iter_foon_files, parse_foon, read_subgraph
from foonql.normalize import (
    LEXNAMES,
    SENSE_LEXNAMES,
    WordNet,
    build_label_index,
    build_wordnet_corpus,
    find_duplicates,
    open_wordnet,
    wu_palmer,
)
from foonql.normalize.wordnet import NOUN, VERB, wordnet_source

DEBIAN = wordnet_source()
MANPAGE = Path("/usr/share/man/man5/lexnames.5WN.gz")
NAMES = ("index.noun", "index.verb", "index.adj", "index.adv", "data.noun", "data.verb", "data.adj", "data.adv",
         "noun.exc", "verb.exc", "adj.exc", "adv.exc", "index.sense", "cntlist.rev")
needs_wordnet = pytest.mark.skipif(not (DEBIAN / "data.noun").exists(),
                                   reason="WordNet data not installed (wordnet-base, wordnet-sense-index)")

# Made-up annotations with real duplicates: plurals, a synonym, a hyponym, an inflected motion.
MADE_UP = ("O1\tbowl\t0\nS1\tempty\nO2\ttomatoes\t1\nS2\tchopped\nM1\tpour\nO1\tbowl\t0\nS3\tcontains\t{tomatoes}\n//\n"
           "O3\ttomato\t1\nS4\twhole\nO4\tknives\t1\nS5\tclean\nM2\tslice\nO3\ttomato\t1\nS6\tsliced\n//\n"
           "O5\tknife\t1\nS5\tclean\nO6\tcilantro\t1\nS4\twhole\nM3\tchop\nO6\tcilantro\t1\nS7\tchopped\n//\n"
           "O7\tcoriander\t1\nS4\twhole\nO8\tfridge\t0\nS8\tclosed\nM4\tmixing\nO9\trefrigerator\t0\nS8\tclosed\n//\n"
           "O1\tbowl\t0\nS3\tcontains\t{tomato}\nM5\tmix\nO1\tbowl\t0\nS3\tcontains\t{tomato}\n//\n")


def _fake_source(folder: Path) -> Path:
    folder.mkdir()
    for name in NAMES:
        (folder / name).write_text(f"  1 This software and database is being provided ({name})\n")
    return folder


def test_the_corpus_layout_is_built_once_and_again_when_the_source_changes(tmp_path):
    source = _fake_source(tmp_path / "wordnet")
    corpus = build_wordnet_corpus(source, tmp_path / "cache")
    assert corpus == tmp_path / "cache" / "nltk_data" / "corpora" / "wordnet"
    assert sorted(path.name for path in corpus.iterdir()) == sorted((*NAMES, "lexnames", "foonql-stamp.json"))
    lines = (corpus / "lexnames").read_text().splitlines()
    assert len(lines) == 45 == len(LEXNAMES)
    for number, line in enumerate(lines):
        fields = line.split("\t")
        assert fields[0] == f"{number:02d}"
        assert fields[2] == str({"noun": 1, "verb": 2, "adj": 3, "adv": 4}[fields[1].split(".")[0]])
    stamp = (corpus / "lexnames").stat().st_mtime_ns
    (tmp_path / "cache" / "wordnet-lookups.json").write_text("{}")
    assert build_wordnet_corpus(source, tmp_path / "cache") == corpus
    assert (corpus / "lexnames").stat().st_mtime_ns == stamp
    (source / "data.noun").write_text("changed\n")
    build_wordnet_corpus(source, tmp_path / "cache")
    assert (corpus / "data.noun").read_text() == "changed\n"
    assert not (tmp_path / "cache" / "wordnet-lookups.json").exists()


@pytest.mark.skipif(not MANPAGE.exists(), reason="the lexnames(5WN) manual page is not installed")
def test_lexnames_is_the_documented_list_of_lexicographer_files():
    text = gzip.decompress(MANPAGE.read_bytes()).decode()
    documented = re.findall(r"^(\d\d)\t(\S+)\s*\t", text, re.MULTILINE)
    assert [name for _, name in documented] == list(LEXNAMES)
    assert [int(number) for number, _ in documented] == list(range(45))


def test_without_the_data_wordnet_is_not_available_and_says_why(tmp_path):
    wordnet = open_wordnet(source=tmp_path / "nowhere", cache=tmp_path / "cache")
    assert not wordnet.available and wordnet.lookup("tomato", NOUN) is None
    assert "WordNet data not found" in wordnet.reason and "wordnet-base" in wordnet.reason
    assert not open_wordnet(use=False).available


def test_wu_palmer_takes_the_best_common_hypernym():
    first = {"cheddar": (0, 9), "cheese": (1, 8), "food": (4, 5), "dairy": (2, 7)}
    second = {"cheese": (0, 8), "food": (3, 5), "dairy": (1, 7)}
    assert wu_palmer(first, second) == (2 * 8 / (1 + 0 + 16), "cheese")
    assert wu_palmer(first, {"stone": (0, 3)}) == (0.0, "")


def _made_up_index():
    return build_label_index([parse_foon(MADE_UP, "made_up.txt")])


def test_without_wordnet_the_stem_rules_still_run_and_the_report_says_so(foon111_dir):
    report = find_duplicates(_made_up_index(), open_wordnet(use=False))
    assert not report.wordnet_used and report.wordnet_note.startswith("WordNet was not used")
    pairs = {(p.kind, p.alias, p.canonical): p for p in report.proposals}
    assert pairs[("object", "tomatoes", "tomato")].evidence[0].rule == "stem"
    assert ("object", "knives", "knife") not in pairs  # Snowball: knive, knife; WordNet is needed
    subgraphs = [read_subgraph(path) for path in iter_foon_files(foon111_dir)]
    report = find_duplicates(build_label_index(subgraphs), None)
    found = {(p.alias, p.canonical): p.evidence[0] for p in report.proposals}
    assert found[("cinammon", "cinnamon")].rule == "spelling"
    assert found[("egg yolk and white", "egg white and yolk")].rule == "word order"
    assert "WordNet was not used" in report.wordnet_note


@pytest.fixture(scope="module")
def wordnet(tmp_path_factory) -> WordNet:
    if not (DEBIAN / "data.noun").exists():
        pytest.skip("WordNet data not installed (wordnet-base, wordnet-sense-index)")
    found = open_wordnet(source=DEBIAN, cache=tmp_path_factory.mktemp("cache"))
    assert found.available and found.version == "3.0"
    return found


@needs_wordnet
@pytest.mark.slow
def test_lookups_give_lemmas_and_senses_and_are_kept_in_the_memo(wordnet):
    tomatoes = wordnet.lookup("tomatoes", NOUN)
    assert tomatoes.lemma == "tomato"
    assert {sense.lexname for sense in tomatoes.senses} >= {"noun.food", "noun.plant"}
    assert wordnet.lookup("scrambled eggs", NOUN).lemma == "scrambled eggs"
    assert wordnet.lookup("eggs and bacon pizza", NOUN) == wordnet.lookup("eggs and bacon pizza", NOUN)
    assert wordnet.lookup("eggs and bacon pizza", NOUN).lemma == "egg and bacon pizza"
    assert wordnet.lookup("sprinkling", VERB).lemma == "sprinkle"
    wordnet.save()
    again = WordNet(wordnet.corpus)
    assert again.lookup("tomatoes", NOUN) == tomatoes and not again.reader_loaded


@needs_wordnet
@pytest.mark.slow
def test_wu_palmer_over_the_memo_follows_the_definition_on_nltk_synsets(wordnet):
    reader = wordnet.nltk_reader()
    labels = ("cheddar", "cheese", "spoon", "teaspoon", "kettle", "pot", "fridge", "refrigerator", "lemon", "lime")
    senses = [sense for label in labels for sense in wordnet.lookup(label, NOUN).senses[:2]]
    for first, second in itertools.combinations(senses, 2):
        one, two = reader.synset(first.name), reader.synset(second.name)
        best = 0.0
        for common in one.common_hypernyms(two):
            depth = common.max_depth() + 1
            up = [min(len(path) - 1 - path.index(common) for path in synset.hypernym_paths() if common in path)
                  for synset in (one, two)]
            best = max(best, 2 * depth / (up[0] + up[1] + 2 * depth))
        assert wu_palmer(first.hypernyms, second.hypernyms)[0] == pytest.approx(best)


@needs_wordnet
@pytest.mark.slow
def test_duplicates_with_wordnet_find_plurals_synonyms_and_close_senses(wordnet):
    report = find_duplicates(_made_up_index(), wordnet)
    assert report.wordnet_used and report.wordnet_note.startswith("WordNet 3.0 was used")
    found = {(p.kind, p.alias, p.canonical): {e.rule for e in p.evidence} for p in report.proposals}
    assert found[("object", "tomatoes", "tomato")] == {"lemma", "stem"}
    assert found[("object", "knives", "knife")] == {"lemma"}
    assert "synonym" in found[("object", "coriander", "cilantro")]
    # fridge and refrigerator occur once each: the shorter label is canonical.
    assert "wu-palmer" in found[("object", "refrigerator", "fridge")]
    assert found[("motion", "mixing", "mix")] == {"lemma", "stem"}
    scores = [p.score for p in report.proposals]
    assert scores == sorted(scores, reverse=True)


@needs_wordnet
@pytest.mark.slow
def test_duplicates_on_foon111_find_its_real_synonyms_and_slips(wordnet, foon111_dir):
    subgraphs = [read_subgraph(path) for path in iter_foon_files(foon111_dir)]
    report = find_duplicates(build_label_index(subgraphs), wordnet)
    found = {(p.alias, p.canonical): p for p in report.proposals}
    assert found[("coriander", "cilantro")].evidence[0].rule == "synonym"
    assert found[("chicken stock", "chicken broth")].evidence[0].rule == "synonym"
    assert found[("cinammon", "cinnamon")].evidence[0].rule == "spelling"
    # cinnamon and cinammon: WordNet knows one of them only, so the slip keeps its full score.
    assert found[("cinammon", "cinnamon")].score > found[("batter", "butter")].score
    for proposal in report.proposals:
        for evidence in proposal.evidence:
            if evidence.rule in ("synonym", "wu-palmer"):
                assert any(lexname in evidence.detail for lexname in SENSE_LEXNAMES["object"])
