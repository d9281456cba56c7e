MODULE IoUnitsArea
    ! InvertDO, and an I/O unit switched off and on: IODisable, IOEnable, IOUnitState, ValidIO
    ! and the ERR_NORUNUNIT of a signal on a disabled unit (units in io_units.io).
    PROC main()
        InvertDO doLamp;
        TPWrite "InvertDO once: " \Num:=DOutput(doLamp);
        InvertDO doLamp;
        TPWrite "InvertDO twice: " \Num:=DOutput(doLamp);
        TPWrite "gripper running: " \Bool:=IOUnitState("Gripper") = IOUNIT_RUNNING;
        TPWrite "gripper \\Phys running: " \Bool:=IOUnitState("Gripper" \Phys) = IOUNIT_PHYS_STATE_RUNNING;
        TPWrite "gripper \\Logic enabled: " \Bool:=IOUnitState("gripper" \Logic) = IOUNIT_LOG_STATE_ENABLED;
        TPWrite "spare unit starts disabled: " \Bool:=IOUnitState("Spare") = IOUNIT_DISABLE;
        IODisable "Gripper", 5;
        TPWrite "after IODisable: " \Bool:=IOUnitState("Gripper") = IOUNIT_DISABLE;
        TPWrite "\\Phys deactivated: " \Bool:=IOUnitState("Gripper" \Phys) = IOUNIT_PHYS_STATE_DEACTIVATED;
        TPWrite "\\Logic disabled: " \Bool:=IOUnitState("Gripper" \Logic) = IOUNIT_LOG_STATE_DISABLED;
        TPWrite "ValidIO(doGrip) on the disabled unit: " \Bool:=ValidIO(doGrip);
        TPWrite "ValidIO(doLamp) on no unit: " \Bool:=ValidIO(doLamp);
        ! Each use of the gripper's signals is ERR_NORUNUNIT while the unit is disabled.
        Set doGrip;
        TPWrite "DInput=" \Num:=DInput(diGripped);
        IOEnable "Gripper", 5;
        Set doGrip;
        TPWrite "after IOEnable doGrip=" \Num:=DOutput(doGrip);
        ! An unknown unit and a negative MaxTime.
        IODisable "NoSuchUnit", 1;
        TPWrite "state of an unknown unit: " \Num:=IOUnitState("NoSuchUnit");
        IOEnable "Gripper", -1;
        TPWrite "IO done";
    ERROR
        IF ERRNO = ERR_NORUNUNIT THEN
            TPWrite "ERR_NORUNUNIT";
        ELSEIF ERRNO = ERR_NAME_INVALID THEN
            TPWrite "ERR_NAME_INVALID";
        ELSEIF ERRNO = ERR_ARGVALERR THEN
            TPWrite "ERR_ARGVALERR";
        ELSE
            TPWrite "another error " \Num:=ERRNO;
        ENDIF
        TRYNEXT;
    ENDPROC
ENDMODULE
