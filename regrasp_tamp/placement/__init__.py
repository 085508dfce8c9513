"""Stable-placement prediction (numpy + torch only; nothing of Drake, the station or the planner)."""
