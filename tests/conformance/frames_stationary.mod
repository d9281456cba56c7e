MODULE FramesStationaryArea
    ! Stationary tools: SToolTCPCalib finds the TCP from four robtargets of a pointing tool that
    ! touched it from four orientations (with the largest and mean distance from it), and
    ! SToolRotCalib the TCP and orientation from the reference tip, a point on the positive z
    ! axis and one towards positive x. Positions that define no frame are ERR_ARGVALERR.
    PERS tooldata stool := [FALSE, [[0, 0, 0], [1, 0, 0, 0]], [2, [0, 0, 50], [1, 0, 0, 0], 0, 0, 0]];
    CONST robtarget p1 := [[501, 100, 300], [1, 0, 0, 0], [0, 0, 0, 0], [9E9, 9E9, 9E9, 9E9, 9E9, 9E9]];
    CONST robtarget p2 := [[499, 100, 300], [0, 1, 0, 0], [0, 0, 0, 0], [9E9, 9E9, 9E9, 9E9, 9E9, 9E9]];
    CONST robtarget p3 := [[500, 102, 300], [0, 0, 1, 0], [0, 0, 0, 0], [9E9, 9E9, 9E9, 9E9, 9E9, 9E9]];
    CONST robtarget p4 := [[500, 98, 300], [0, 0, 0, 1], [0, 0, 0, 0], [9E9, 9E9, 9E9, 9E9, 9E9, 9E9]];
    VAR robtarget tip;
    VAR robtarget zpos;
    VAR robtarget xpos;
    VAR num max_err;
    VAR num mean_err;

    PROC main()
        SToolTCPCalib p1, p2, p3, p4, stool, max_err, mean_err;
        TPWrite "TCP " \Pos:=stool.tframe.trans;
        TPWrite "rot unchanged " \Orient:=stool.tframe.rot;
        TPWrite "max " \Num:=max_err;
        TPWrite "mean " \Num:=mean_err;
        TPWrite "load kept " \Num:=stool.tload.mass;
        ! z along world x, x along world y: 120 degrees about (1, 1, 1).
        tip := p1;
        tip.trans := [500, 100, 300];
        zpos := tip;
        zpos.trans := [600, 100, 300];
        xpos := tip;
        xpos.trans := [500, 250, 300];
        SToolRotCalib tip, zpos, xpos, stool;
        TPWrite "TCP " \Pos:=stool.tframe.trans;
        TPWrite "rot " \Orient:=stool.tframe.rot;
        xpos.trans := [700, 100, 300];
        SToolRotCalib tip, zpos, xpos, stool;
        TPWrite "not reached";
    ERROR
        TPWrite "collinear x position: ERR_ARGVALERR " \Bool:=ERRNO = ERR_ARGVALERR;
        TPWrite "tool unchanged " \Orient:=stool.tframe.rot;
    ENDPROC
ENDMODULE
