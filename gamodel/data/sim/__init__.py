"""The simulator: joint-angle motions (walking, tap dance, golf) and their detections in cameras."""
