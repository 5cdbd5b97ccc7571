"""What each notebook's exam questions build on, as the exam's logic says (not read from the
explorers): revealing a question shows these earlier ones too. By notebook, one tuple per
question of its explorer, of the indices (0-based) of the questions it presupposes.

- 01: the secondary workspace (question 2) is drawn over the primary one (question 1);
- 02: the singular configurations and eq. (1) are revealed independently;
- 03: the maximum of H (question 2) is read from question 1's plot of H;
- 04: the profiles (question 2) and whether the motion is unique (question 3) are those of
  question 1's fastest motion.
"""

PRESUPPOSES = {"01": ((), (0,)), "02": ((), ()), "03": ((), (0,)), "04": ((), (0,), (0,))}


def shown_with(number: str, revealed: set[int]) -> set[int]:
    """The questions whose answers are shown when those ``revealed`` are (0-based)."""
    out = set(revealed)
    for k in revealed:
        out |= set(PRESUPPOSES[number][k])
    return out
