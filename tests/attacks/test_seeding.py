import pytest

from attacks.seeding import derive_seed


def test_neighbouring_keys_never_meet() -> None:
    """The old stride seed * S + restart * S made (s, r + 1) equal (s + 1, r)."""
    seeds = {derive_seed(s, case, r) for s in range(20) for case in range(20) for r in range(5)}
    assert len(seeds) == 20 * 20 * 5
    assert derive_seed(0, 1) != derive_seed(1, 0)


def test_the_documented_limits_of_the_key_words() -> None:
    assert derive_seed(1) == derive_seed(1, 0)  # trailing zero words are padding
    assert derive_seed(2**32) == derive_seed(0, 1)  # a key splits into 32-bit words


def test_same_keys_same_seed_in_range() -> None:
    assert derive_seed(3, 7) == derive_seed(3, 7)
    assert 0 <= derive_seed(2**40, 5) < 2**63


def test_negative_keys_are_refused() -> None:
    with pytest.raises(ValueError, match=">= 0"):
        derive_seed(-1)
