"""The verdicts a claim can get (results/claims.json's vocabulary), and those of an earlier
policy as old builds' claims files name them; docs/claims.md says what each means."""

REPRODUCED, DIRECTION, UNDECIDED = "reproduced", "reproduced in direction only", "undecided"
NOT_REPRODUCED, NOT_RUN = "not reproduced", "not run"
VERDICTS = (REPRODUCED, DIRECTION, UNDECIDED, NOT_REPRODUCED, NOT_RUN)  # the order the counts are given in
# a claim over several N (or parts) takes the worst: one N's miss is the claim's, one N undecided leaves it so
WORST = (REPRODUCED, UNDECIDED, DIRECTION, NOT_REPRODUCED, NOT_RUN)
DECISIVE = (REPRODUCED, DIRECTION, NOT_REPRODUCED)
COLOURS = {  # of each verdict, in the HTML report and the forest plot
    REPRODUCED: "#15803d",
    DIRECTION: "#a16207",
    UNDECIDED: "#1d4ed8",
    NOT_REPRODUCED: "#b91c1c",
    NOT_RUN: "#6b7280",
}
# each verdict in the words of replication studies, as the report's page 1 maps them: ReScience C's
# [Re] and [¬Re], and the sense of ACM's "Results Reproduced" badge
KNOWN_AS = {
    REPRODUCED: "[Re]: reproduced, in the sense of ACM's Results Reproduced",
    DIRECTION: "short of [Re]: the direction reproduced, not the size",
    UNDECIDED: "neither [Re] nor [¬Re]: this build's seeds or episodes cannot tell",
    NOT_REPRODUCED: "[¬Re]: not reproduced",
    NOT_RUN: "no verdict: the metrics it needs were not built",
}
# an earlier policy's verdicts, as old builds' claims files name them (claims-diff reads them)
EARLIER = {
    "holds": REPRODUCED,
    "holds in direction only": DIRECTION,
    "inconclusive": UNDECIDED,
    "does not hold": NOT_REPRODUCED,
}
