"""The paper's evaluation, reproducible with one command (``lamp-pddl evaluate``).

``runs`` learns models from demo samples of a pool and solves every test task with them and
with the hand-written expert model, appending one record per solve (``records``); ``summary``
turns records into the success, generalization and time tables; ``figures`` draws the paper's
Fig. 4a/4b and solve time against objects; ``report`` puts the tables and figures of several
domains into the README.
"""
