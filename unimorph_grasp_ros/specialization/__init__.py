"""Specialization of the shipped weights to one hand: its own verified grasps, a short fine-tune, a held-out
evaluation that decides, and a checkpoint folder the node and the CLI look hands up in (`registry`).

Stages (`pipeline.specialize`): check -> synthesize -> finetune -> evaluate -> report, resumable at each.
Importing this package imports nothing heavy: the node imports `registry` alone.
"""
