# Unit tests of the issue-4 components (oriented frames, height rings, noise level, normal-height update).
nonlocal_add_test(test_oriented_frames)
nonlocal_add_test(test_height_ring_descriptor)
nonlocal_add_test(test_normal_noise_estimation)
nonlocal_add_test(test_normal_height_update)
