/*
 * Tests of dc_voronoi_*, written once for both precisions: included by
 * test_voronoi.c with REAL = double, SUF = (empty) and again with
 * REAL = float, SUF = _f32.
 */
#define VCAT_(a, b) a##b
#define VCAT(a, b) VCAT_(a, b)
#define V(name) VCAT(name, SUF)

/* Calls `call`, expects `status`, and checks that the bytes at `buf` did not
 * change. */
#define V_UNTOUCHED(call, status, buf, size)                                 \
    do {                                                                     \
        static unsigned char before_[size];                                  \
        memcpy(before_, (buf), (size));                                      \
        CHECK_STATUS(call, status);                                          \
        CHECK(memcmp(before_, (buf), (size)) == 0);                          \
    } while (0)

static int V(voronoi_suite)(dc_voronoi_workspace *ws, double tol) {
    int failures_before = dc_failures;
    const REAL r = (REAL)0.5e-3; /* 0.5 mm spheres on a cubic lattice */
    V(dc_vec3) pos[27], centre, moved[27], disp[27], zero;
    REAL radii[27];
    uint32_t ids[26];
    V(dc_voronoi_cell) cell, cell2;
    V(dc_voronoi_face) faces[26], faces2[27], wall_faces[1];
    V(dc_wall) wall;
    size_t k, n = 0;
    int i, j, l, shared = 0;
    REAL v_lin, err;

    memset(&zero, 0, sizeof zero);
    for (i = -1; i <= 1; i++)
        for (j = -1; j <= 1; j++)
            for (l = -1; l <= 1; l++) {
                pos[n].x = (REAL)(2 * i) * r;
                pos[n].y = (REAL)(2 * j) * r;
                pos[n].z = (REAL)(2 * l) * r;
                radii[n] = r;
                n++;
            }
    centre = pos[13]; /* (0, 0, 0) */
    for (k = 0, n = 0; k < 27; k++)
        if (k != 13) ids[n++] = (uint32_t)k;

    /* Indexed neighbours: a cube of side 2 r with six faces of area 4 r^2. */
    CHECK_STATUS(V(dc_voronoi_cell_compute)(ws, DC_VORONOI_PLAIN | DC_VORONOI_ERROR_ESTIMATE,
                                            &centre, r, pos, 27, radii, 27, ids, 26, NULL, 0,
                                            4 * r, r, &cell, faces, 26, NULL, 0),
                 DC_STATUS_OK);
    CHECK(cell.error_weights == 1);
    CHECK_CLOSE(cell.volume, 8.0 * r * r * r, tol);
    CHECK_CLOSE(cell.surface_area, 24.0 * r * r, tol);
    CHECK(cell.faces == 6 && cell.complete == 1 && cell.empty == 0 && cell.touches_bound == 0);
    CHECK_CLOSE(cell.max_vertex_distance, sqrt(3.0) * r, tol);
    for (k = 0; k < 26; k++) {
        if (!faces[k].shared) {
            CHECK(faces[k].area == 0);
            continue;
        }
        shared++;
        CHECK_CLOSE(faces[k].area, 4.0 * r * r, tol);
        CHECK_CLOSE(faces[k].distance, r, tol);
        CHECK_CLOSE(faces[k].centre_distance, 2.0 * r, tol);
        /* Four edges of length 2 r at right angles: W = 8 r; the corners
         * are sqrt(2) r from the centroid. */
        CHECK_CLOSE(faces[k].edge_weight, 8.0 * r, tol);
        CHECK_CLOSE(faces[k].extent, sqrt(2.0) * r, tol);
        CHECK(faces[k].vertices == 4);
        /* dV/dx_j = (A/d)(x_j - c) = 2 r^2 n. */
        CHECK_CLOSE(faces[k].dvolume_dposition.x, 2.0 * r * r * faces[k].normal.x, tol);
        CHECK(fabs(faces[k].centroid.x - r * faces[k].normal.x) < tol * r);
    }
    CHECK(shared == 6);

    /* Gathered neighbours (DC_VORONOI_GATHERED: every position, the particle
     * itself included and ignored) and radical planes with equal radii: the
     * same cell. */
    CHECK_STATUS(V(dc_voronoi_cell_compute)(ws, DC_VORONOI_RADICAL | DC_VORONOI_GATHERED, &centre,
                                            r, pos, 27, radii, 27, NULL, 0, NULL, 0, 4 * r, r,
                                            &cell2, faces2, 27, NULL, 0),
                 DC_STATUS_OK);
    CHECK_CLOSE(cell2.volume, cell.volume, tol);
    CHECK(cell2.error_weights == 0); /* not asked for */
    CHECK(faces2[14].edge_weight == 0 && faces2[14].extent == 0);
    /* By symmetry the particle's own gradient vanishes. */
    CHECK(fabs(cell2.dvolume_dposition.x) + fabs(cell2.dvolume_dposition.y) +
              fabs(cell2.dvolume_dposition.z) <
          tol * r * r);
    CHECK(faces2[13].shared == 0);
    /* dV/dR_p = sum A R_p / d = 6 (4 r^2) r / (2 r) = 12 r^2. */
    CHECK_CLOSE(cell2.dvolume_dradius, 12.0 * r * r, tol);
    CHECK_CLOSE(faces2[14].dvolume_dradius, -2.0 * r * r, tol);

    /* An empty index list means no neighbours, whether its pointer is NULL
     * or not (an empty std::vector's data(), malloc(0)): the starting cube
     * of half-width cutoff, open, with no neighbour face, and in the face
     * list only cube faces. */
    {
        uint32_t one_id[1];
        const uint32_t *empty_lists[2];
        V(dc_voronoi_face_entry) cube[DC_VORONOI_MAX_FACES];
        size_t n_cube = 0;
        one_id[0] = 0;
        empty_lists[0] = NULL;
        empty_lists[1] = one_id;
        for (k = 0; k < 2; k++) {
            CHECK_STATUS(V(dc_voronoi_cell_compute)(ws, DC_VORONOI_PLAIN, &centre, r, pos, 27,
                                                    NULL, 0, empty_lists[k], 0, NULL, 0, 4 * r,
                                                    r, &cell2, NULL, 0, NULL, 0),
                         DC_STATUS_OK);
            CHECK(cell2.touches_bound == 1 && cell2.complete == 0 && cell2.faces == 6);
            CHECK_CLOSE(cell2.volume, 512.0 * r * r * r, tol);
            CHECK_STATUS(V(dc_voronoi_cell_compute_list)(
                             ws, DC_VORONOI_RADICAL, &centre, r, pos, 27, radii, 27,
                             empty_lists[k], 0, NULL, 0, 4 * r, r, &cell2, cube,
                             DC_VORONOI_MAX_FACES, &n_cube),
                         DC_STATUS_OK);
            CHECK(n_cube == 6);
            for (n = 0; n < n_cube && n < DC_VORONOI_MAX_FACES; n++)
                CHECK(cube[n].kind == DC_VORONOI_SOURCE_BOUND);
        }
    }

    /* A wall through the centre, normal +z: half the cube. */
    memset(&wall, 0, sizeof wall);
    wall.normal.z = 1;
    CHECK_STATUS(V(dc_voronoi_cell_compute)(ws, DC_VORONOI_PLAIN, &centre, r, pos, 27, NULL, 0,
                                            ids, 26, &wall, 1, 4 * r, r, &cell2, NULL, 0,
                                            wall_faces, 1),
                 DC_STATUS_OK);
    CHECK_CLOSE(cell2.volume, 4.0 * r * r * r, tol);
    CHECK(wall_faces[0].shared == 1);
    CHECK_CLOSE(wall_faces[0].area, 4.0 * r * r, tol);
    CHECK_CLOSE(wall_faces[0].normal.z, -1.0, tol);

    /* The compact face list: the same cell and, entry by entry, the record
     * dc_voronoi_cell_compute writes for that partner, bit for bit; a wall;
     * an open cell (its cube faces listed, the areas adding up to the
     * surface); too small a buffer: DC_STATUS_ERR_CAPACITY, nothing written. */
    {
        V(dc_voronoi_face_entry) list[DC_VORONOI_MAX_FACES], small[5];
        V(dc_voronoi_cell) cell3;
        size_t n_faces = 99, n_small = 99;
        REAL sum = 0;
        CHECK_STATUS(V(dc_voronoi_cell_compute_list)(
                         ws, DC_VORONOI_PLAIN | DC_VORONOI_ERROR_ESTIMATE, &centre, r, pos, 27,
                         radii, 27, ids, 26, NULL, 0, 4 * r, r, &cell3, list,
                         DC_VORONOI_MAX_FACES, &n_faces),
                     DC_STATUS_OK);
        CHECK(memcmp(&cell3, &cell, sizeof cell) == 0);
        CHECK(n_faces == 6);
        for (k = 0; k < n_faces && k < DC_VORONOI_MAX_FACES; k++) {
            CHECK(list[k].kind == DC_VORONOI_SOURCE_NEIGHBOUR && list[k].index < 26);
            if (list[k].index < 26)
                CHECK(memcmp(&list[k].face, &faces[list[k].index], sizeof list[k].face) == 0);
        }
        CHECK_STATUS(V(dc_voronoi_cell_compute_list)(ws, DC_VORONOI_PLAIN, &centre, r, pos, 27,
                                                     NULL, 0, ids, 26, &wall, 1, 4 * r, r,
                                                     &cell3, list, DC_VORONOI_MAX_FACES,
                                                     &n_faces),
                     DC_STATUS_OK);
        CHECK(n_faces == 6);
        for (k = 0, shared = 0; k < n_faces && k < DC_VORONOI_MAX_FACES; k++)
            if (list[k].kind == DC_VORONOI_SOURCE_WALL) {
                shared++;
                CHECK(list[k].index == 0);
                CHECK(memcmp(&list[k].face, &wall_faces[0], sizeof wall_faces[0]) == 0);
            }
        CHECK(shared == 1);
        /* Only the six face neighbours listed, cutoff 1.5 r: the cube of
         * half-width 1.5 r is cut by the six bisectors at r, so the cell is
         * closed; with the +x neighbour dropped, the cube face at 1.5 r is
         * left: an open cell. */
        {
            uint32_t five[5] = {4, 10, 12, 14, 16}; /* all but +x (22) */
            CHECK_STATUS(V(dc_voronoi_cell_compute_list)(ws, DC_VORONOI_PLAIN, &centre, r, pos,
                                                         27, NULL, 0, five, 5, NULL, 0,
                                                         (REAL)1.5 * r, r, &cell3, list,
                                                         DC_VORONOI_MAX_FACES, &n_faces),
                         DC_STATUS_OK);
            CHECK(cell3.touches_bound == 1 && cell3.complete == 0);
            CHECK(n_faces == 6 && cell3.faces == 6);
            for (k = 0, shared = 0; k < n_faces && k < DC_VORONOI_MAX_FACES; k++) {
                sum += list[k].face.area;
                if (list[k].kind == DC_VORONOI_SOURCE_BOUND) {
                    shared++;
                    CHECK(list[k].index == 0);
                    CHECK_CLOSE(list[k].face.distance, 1.5 * r, tol);
                }
            }
            CHECK(shared == 1);
            CHECK_CLOSE(sum, cell3.surface_area, tol);
            CHECK_CLOSE(cell3.volume, 2.5 * 4.0 * r * r * r, tol);
        }
        memset(small, 0x5a, sizeof small);
        memset(&cell3, 0x5a, sizeof cell3);
        V_UNTOUCHED(V(dc_voronoi_cell_compute_list)(ws, DC_VORONOI_PLAIN, &centre, r, pos, 27,
                                                    NULL, 0, ids, 26, NULL, 0, 4 * r, r, &cell3,
                                                    small, 5, &n_small),
                    DC_STATUS_ERR_CAPACITY, small, sizeof small);
        CHECK(n_small == 99);
        CHECK(((unsigned char *)&cell3)[0] == 0x5a);
        V_UNTOUCHED(V(dc_voronoi_cell_compute_list)(ws, DC_VORONOI_PLAIN, &centre, r, pos, 27,
                                                    NULL, 0, ids, 26, NULL, 0, 4 * r, r, &cell3,
                                                    small, 5, NULL),
                    DC_STATUS_ERR_NULL_POINTER, small, sizeof small);
        V_UNTOUCHED(V(dc_voronoi_cell_compute_list)(ws, DC_VORONOI_PLAIN, &centre, r, pos, 27,
                                                    NULL, 0, ids, 26, NULL, 0, 4 * r, r, &cell3,
                                                    NULL, 5, &n_small),
                    DC_STATUS_ERR_NULL_POINTER, &cell3, sizeof cell3);
        V_UNTOUCHED(V(dc_voronoi_cell_compute_list)(ws, 8, &centre, r, pos, 27, NULL, 0, ids, 26,
                                                    NULL, 0, 4 * r, r, &cell3, small, 5,
                                                    &n_small),
                    DC_STATUS_ERR_UNKNOWN_OPTION, &cell3, sizeof cell3);
        CHECK(n_small == 99);
    }

    /* Linearised volume: a compression by 0.1 % plus an irregular pattern of
     * 1e-4 r; compare with the exact cell of the moved neighbours. */
    for (k = 0; k < 27; k++) {
        int m = (int)k;
        disp[k].x = (REAL)(-1e-3 * pos[k].x + 1e-4 * r * (double)((m * 7) % 5 - 2));
        disp[k].y = (REAL)(-1e-3 * pos[k].y + 1e-4 * r * (double)((m * 3) % 7 - 3));
        disp[k].z = (REAL)(-1e-3 * pos[k].z + 1e-4 * r * (double)((m * 5) % 3 - 1));
        moved[k].x = pos[k].x + disp[k].x;
        moved[k].y = pos[k].y + disp[k].y;
        moved[k].z = pos[k].z + disp[k].z;
    }
    {
        V(dc_vec3) nd[26];
        for (k = 0; k < 26; k++) nd[k] = disp[ids[k]];
        CHECK_STATUS(V(dc_voronoi_volume_linear)(&cell, &disp[13], 0, faces, 26, nd, 26, NULL, 0,
                                                 NULL, 0, NULL, 0, &v_lin, &err),
                     DC_STATUS_OK);
    }
    CHECK_STATUS(V(dc_voronoi_cell_compute)(ws, DC_VORONOI_PLAIN, &moved[13], r, moved, 27, NULL,
                                            0, ids, 26, NULL, 0, 4 * r, r, &cell2, NULL, 0, NULL,
                                            0),
                 DC_STATUS_OK);
    CHECK(err > 0);
    CHECK(fabs((double)v_lin - (double)cell2.volume) <= (double)err + tol * (double)cell.volume);
    /* ... and it captures the first-order change. */
    CHECK(fabs((double)v_lin - (double)cell2.volume) <
          0.1 * fabs((double)cell2.volume - (double)cell.volume) + tol * (double)cell.volume);

    /* Radical: a coincident larger neighbour empties the cell. */
    {
        V(dc_vec3) c1[1];
        REAL big[1];
        c1[0] = centre;
        big[0] = 2 * r;
        CHECK_STATUS(V(dc_voronoi_cell_compute)(ws, DC_VORONOI_RADICAL | DC_VORONOI_GATHERED,
                                                &centre, r, c1, 1, big, 1, NULL, 0, NULL, 0,
                                                4 * r, r, &cell2, faces2, 1, NULL, 0),
                     DC_STATUS_OK);
        CHECK(cell2.empty == 1 && cell2.volume == 0 && cell2.faces == 0 && faces2[0].shared == 0);
    }

    /* Bad input: the documented status, and every output untouched. */
    {
        const REAL nan_ = (REAL)NAN;
        V(dc_vec3) bad = centre;
        REAL bad_radii[27];
        uint32_t bad_ids[26];
        memcpy(bad_radii, radii, sizeof radii);
        memcpy(bad_ids, ids, sizeof ids);
        memset(&cell2, 0x5a, sizeof cell2);
        memset(faces2, 0x5a, sizeof faces2);
        V_UNTOUCHED(V(dc_voronoi_cell_compute)(NULL, 0, &centre, r, pos, 27, NULL, 0, ids, 26,
                                               NULL, 0, 4 * r, r, &cell2, faces2, 26, NULL, 0),
                    DC_STATUS_ERR_NULL_POINTER, faces2, sizeof faces2);
        V_UNTOUCHED(V(dc_voronoi_cell_compute)(ws, 0, NULL, r, pos, 27, NULL, 0, ids, 26, NULL, 0,
                                               4 * r, r, &cell2, faces2, 26, NULL, 0),
                    DC_STATUS_ERR_NULL_POINTER, &cell2, sizeof cell2);
        V_UNTOUCHED(V(dc_voronoi_cell_compute)(ws, 0, &centre, r, NULL, 27, NULL, 0, ids, 26, NULL,
                                               0, 4 * r, r, &cell2, faces2, 26, NULL, 0),
                    DC_STATUS_ERR_NULL_POINTER, &cell2, sizeof cell2);
        V_UNTOUCHED(V(dc_voronoi_cell_compute)(ws, 0, &centre, r, pos, 27, NULL, 0, ids, 26, NULL,
                                               0, 4 * r, r, NULL, faces2, 26, NULL, 0),
                    DC_STATUS_ERR_NULL_POINTER, faces2, sizeof faces2);
        V_UNTOUCHED(V(dc_voronoi_cell_compute)(ws, 15, &centre, r, pos, 27, NULL, 0, ids, 26, NULL,
                                               0, 4 * r, r, &cell2, faces2, 26, NULL, 0),
                    DC_STATUS_ERR_UNKNOWN_OPTION, &cell2, sizeof cell2);
        /* A gathered list takes no index list. */
        V_UNTOUCHED(V(dc_voronoi_cell_compute)(ws, DC_VORONOI_GATHERED, &centre, r, pos, 27, NULL,
                                               0, ids, 26, NULL, 0, 4 * r, r, &cell2, faces2, 26,
                                               NULL, 0),
                    DC_STATUS_ERR_INCONSISTENT, &cell2, sizeof cell2);
        V_UNTOUCHED(V(dc_voronoi_cell_compute_list)(ws, DC_VORONOI_GATHERED, &centre, r, pos, 27,
                                                    NULL, 0, NULL, 3, NULL, 0, 4 * r, r, &cell2,
                                                    NULL, 0, &n),
                    DC_STATUS_ERR_NULL_POINTER, &cell2, sizeof cell2);
        bad.y = nan_;
        V_UNTOUCHED(V(dc_voronoi_cell_compute)(ws, 0, &bad, r, pos, 27, NULL, 0, ids, 26, NULL, 0,
                                               4 * r, r, &cell2, faces2, 26, NULL, 0),
                    DC_STATUS_ERR_NON_FINITE, faces2, sizeof faces2);
        V_UNTOUCHED(V(dc_voronoi_cell_compute)(ws, 0, &centre, r, pos, 27, NULL, 0, ids, 26, NULL,
                                               0, nan_, r, &cell2, faces2, 26, NULL, 0),
                    DC_STATUS_ERR_NON_FINITE, &cell2, sizeof cell2);
        V_UNTOUCHED(V(dc_voronoi_cell_compute)(ws, 0, &centre, r, pos, 27, NULL, 0, ids, 26, NULL,
                                               0, 0, r, &cell2, faces2, 26, NULL, 0),
                    DC_STATUS_ERR_OUT_OF_DOMAIN, &cell2, sizeof cell2);
        bad_radii[5] = -r;
        V_UNTOUCHED(V(dc_voronoi_cell_compute)(ws, 1, &centre, r, pos, 27, bad_radii, 27, ids, 26,
                                               NULL, 0, 4 * r, r, &cell2, faces2, 26, NULL, 0),
                    DC_STATUS_ERR_OUT_OF_DOMAIN, faces2, sizeof faces2);
        V_UNTOUCHED(V(dc_voronoi_cell_compute)(ws, 1, &centre, r, pos, 27, NULL, 0, ids, 26, NULL,
                                               0, 4 * r, r, &cell2, faces2, 26, NULL, 0),
                    DC_STATUS_ERR_INCONSISTENT, &cell2, sizeof cell2);
        V_UNTOUCHED(V(dc_voronoi_cell_compute)(ws, 0, &centre, r, pos, 27, NULL, 0, ids, 26, NULL,
                                               0, 4 * r, r, &cell2, faces2, 25, NULL, 0),
                    DC_STATUS_ERR_INCONSISTENT, faces2, sizeof faces2);
        bad_ids[3] = 27;
        V_UNTOUCHED(V(dc_voronoi_cell_compute)(ws, 0, &centre, r, pos, 27, NULL, 0, bad_ids, 26,
                                               NULL, 0, 4 * r, r, &cell2, faces2, 26, NULL, 0),
                    DC_STATUS_ERR_INCONSISTENT, faces2, sizeof faces2);
        memset(&wall, 0, sizeof wall);
        V_UNTOUCHED(V(dc_voronoi_cell_compute)(ws, 0, &centre, r, pos, 27, NULL, 0, ids, 26,
                                               &wall, 1, 4 * r, r, &cell2, faces2, 26, NULL, 0),
                    DC_STATUS_ERR_OUT_OF_DOMAIN, &cell2, sizeof cell2);
        v_lin = err = (REAL)7;
        V_UNTOUCHED(V(dc_voronoi_volume_linear)(&cell, &zero, 0, faces, 26, disp, 25, NULL, 0,
                                                NULL, 0, NULL, 0, &v_lin, &err),
                    DC_STATUS_ERR_INCONSISTENT, &v_lin, sizeof v_lin);
        V_UNTOUCHED(V(dc_voronoi_volume_linear)(NULL, &zero, 0, faces, 26, disp, 26, NULL, 0,
                                                NULL, 0, NULL, 0, &v_lin, &err),
                    DC_STATUS_ERR_NULL_POINTER, &err, sizeof err);
        V_UNTOUCHED(V(dc_voronoi_volume_linear)(&cell, &zero, nan_, faces, 26, disp, 26, NULL, 0,
                                                NULL, 0, NULL, 0, &v_lin, &err),
                    DC_STATUS_ERR_NON_FINITE, &v_lin, sizeof v_lin);
        /* An error estimate needs a cell computed with the estimate. */
        CHECK_STATUS(V(dc_voronoi_cell_compute)(ws, DC_VORONOI_PLAIN, &centre, r, pos, 27, NULL,
                                                0, ids, 26, NULL, 0, 4 * r, r, &cell2, NULL, 0,
                                                NULL, 0),
                     DC_STATUS_OK);
        V_UNTOUCHED(V(dc_voronoi_volume_linear)(&cell2, &zero, 0, NULL, 0, NULL, 0, NULL, 0,
                                                NULL, 0, NULL, 0, &v_lin, &err),
                    DC_STATUS_ERR_INCONSISTENT, &v_lin, sizeof v_lin);
        CHECK_STATUS(V(dc_voronoi_volume_linear)(&cell2, &zero, 0, NULL, 0, NULL, 0, NULL, 0,
                                                 NULL, 0, NULL, 0, &v_lin, NULL),
                     DC_STATUS_OK);
        CHECK_CLOSE(v_lin, 8.0 * r * r * r, tol);
    }
    return dc_failures - failures_before;
}

#undef V
#undef VCAT
#undef VCAT_
#undef V_UNTOUCHED
